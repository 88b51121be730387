#!/usr/bin/env bash
# Installs the npm clients of package.json (pinned, with package-lock.json) and their scripts into
# DEST, the tests' own scratch folder: a CTest fixture runs it outside the network namespace the
# system tests run in, which has no route to npm. Never part of the product.
#   test/clients/install.sh DEST
# When node or npm is missing or the registry cannot be reached, it writes DEST/SKIP with the
# reason instead, and the tests that need the clients skip with that message.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
dest=$1
mkdir -p "$dest"
rm -f "$dest/SKIP"
skip() { echo "$*" >"$dest/SKIP"; echo "clients: $*" >&2; exit 0; }
command -v node >/dev/null && command -v npm >/dev/null ||
    skip "node and npm are missing (Debian: apt-get install nodejs npm)"
cp "$here"/*.mjs "$dest/"
# npm ci only when the lock changed since the last install.
if ! cmp -s "$here/package-lock.json" "$dest/package-lock.json" || [ ! -d "$dest/node_modules" ]; then
    cp "$here/package.json" "$here/package-lock.json" "$dest/"
    timeout 300 npm ci --prefix "$dest" --no-audit --no-fund --loglevel=error >"$dest/npm.log" 2>&1 ||
        { rm -f "$dest/package-lock.json"; skip "npm ci could not install the clients (no route to the registry?): $(tail -n 3 "$dest/npm.log")"; }
fi
echo "clients: ready in $dest"
