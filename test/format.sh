#!/usr/bin/env bash
# Every C++ file is formatted as .clang-format says (clang-format 14, from Debian 12; build.sh
# installs it). Prints the files that are not and fails if there is one; `clang-format -i FILE`
# fixes them.
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
command -v clang-format >/dev/null || { echo "format: clang-format is missing (launch/build.sh installs it)" >&2; exit 1; }
bad=0
while IFS= read -r -d '' f; do
    clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || { echo "format: $f" >&2; bad=1; }
done < <(find common config msgs world node run test -name '*.cpp' -print0 -o -name '*.hpp' -print0)
[ "$bad" -eq 0 ] && echo "format: every file matches .clang-format"
exit "$bad"
