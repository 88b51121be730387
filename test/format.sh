#!/usr/bin/env bash
# Every C++ file is formatted as .clang-format says (clang-format 14, from Debian 12; build.sh
# installs it). Prints the files that are not and fails if there is one; `clang-format -i FILE`
# fixes them.
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
command -v clang-format >/dev/null || { echo "format: clang-format is missing (launch/build.sh installs it)" >&2; exit 1; }
# One clang-format per 40 files (one per file took half a minute of the suite);
# its own messages name each file that is not formatted.
out=$(find common config msgs world node run test \( -name '*.cpp' -o -name '*.hpp' \) -print0 |
      xargs -0 -n 40 clang-format --dry-run -Werror 2>&1) && { echo "format: every file matches .clang-format"; exit 0; }
bad=$(grep -oE '^[^:]+\.[ch]pp:[0-9]+:[0-9]+: error' <<<"$out" | cut -d: -f1 | sort -u || true)
[ -n "$bad" ] || { echo "format: clang-format failed: $out" >&2; exit 1; }
sed 's/^/format: /' <<<"$bad" >&2
exit 1
