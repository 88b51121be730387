#!/usr/bin/env bash
# The folders are the architecture (README "Layout"): each layer includes only layers below it.
#   common/  <  config/  <  msgs/  <  world/, node/ (side by side)  <  run/
# Prints every include that breaks the rule and fails if there is one.
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
bad=0
check() { # check DIR FORBIDDEN-PREFIX... : no source in DIR includes "PREFIX/..."
    local dir=$1; shift
    for prefix in "$@"; do
        while IFS= read -r hit; do
            echo "layering: $hit" >&2
            bad=1
        done < <(grep -rnE "^#include \"$prefix/" "$dir" --include='*.cpp' --include='*.hpp' || true)
    done
}
check common config msgs world node run
check config msgs world node run
check msgs world node run
check world node run
check node world run
[ "$bad" -eq 0 ] && echo "layering: every include goes down a layer"
exit "$bad"
