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

# Inside a layer, each folder includes only the folders it is listed with (a new folder must be
# added here, where its place in the plan is decided).
plan=(
    "node/chain:"
    "node/chain_files: chain"
    "node/controller:"
    "node/sync: chain"
    "node/net: chain sync"
    "node/trigger: chain sync"
    "node/robot: chain controller net sync trigger"
    "node/byzantine: chain controller robot sync"
    "node/drive: chain chain_files robot sync"
    "node/dds: chain chain_files drive robot sync"
    "world/core:"
    "world/io: core"
    "world/drive: core io"
    "world/dds: core drive io"
    "run/metrics:"
    "run/monitor:"
    "run/progress:"
    "run/sim: metrics"
)
allowed_in() { # allowed_in FOLDER: the folders it may include, or "?" when the plan lacks it
    local entry
    for entry in "${plan[@]}"; do
        [ "${entry%%:*}" = "$1" ] && { echo "${entry#*:}"; return; }
    done
    echo "?"
}
for layer in node world run; do
    for dir in "$layer"/*/; do
        dir=${dir%/}
        allowed=$(allowed_in "$dir")
        if [ "$allowed" = "?" ]; then
            echo "layering: $dir is in no place of test/layering.sh's plan" >&2
            bad=1
            continue
        fi
        while IFS= read -r hit; do
            included=$(sed -E "s|.*#include \"$layer/([a-z_]+)/.*|\1|" <<<"$hit")
            [ "$included" = "$(basename "$dir")" ] && continue
            case " $allowed " in *" $included "*) continue ;; esac
            echo "layering: $hit ($dir may include only:${allowed:- nothing of $layer/})" >&2
            bad=1
        done < <(grep -rnE "^#include \"$layer/[a-z_]+/" "$dir" --include='*.cpp' --include='*.hpp' || true)
    done
done
# The sweep's Python modules import one another without a circle, counting imports inside
# functions, which hide one.
python_circles() {
    /usr/bin/python3 - "$1" <<'PY'
import ast, os, sys
folder = sys.argv[1]
mods = {f[:-3] for f in os.listdir(folder) if f.endswith(".py")}
deps = {}
for m in mods:
    tree = ast.parse(open(os.path.join(folder, m + ".py"), encoding="utf-8").read())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name in mods}
        elif isinstance(node, ast.ImportFrom) and node.module in mods:
            found.add(node.module)
    deps[m] = found - {m}
def cycle_from(start):
    stack = [(start, [start])]
    while stack:
        m, path = stack.pop()
        for d in sorted(deps[m]):
            if d == start:
                return path + [d]
            if d not in path:
                stack.append((d, path + [d]))
    return None
seen = set()
for m in sorted(mods):
    c = cycle_from(m)
    if c and frozenset(c) not in seen:
        seen.add(frozenset(c))
        print(" -> ".join(c))
PY
}
while IFS= read -r circle; do
    echo "layering: launch/sweep imports in a circle: $circle" >&2
    bad=1
done < <(python_circles launch/sweep)
[ "$bad" -eq 0 ] && echo "layering: every include goes down a layer or the plan inside it, and the sweep's modules import without a circle"
exit "$bad"
