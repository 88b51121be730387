#!/usr/bin/env bash
# Golden runs (issue 26): every file swarm-sim writes for the runs of runs.txt, by SHA-256, against
# the sums in SUMS captured on main before the refactoring of the tick driver and protocols
# began; the block stores, which swarm-sim writes since the tick drivers own them (world/drive,
# node/drive), were added then, the others unchanged. A refactoring keeps them byte-identical;
# the DDS path is held to swarm-sim's bytes by the system tests. A change that means to alter a run's bytes regenerates them with --update
# and says why in its commit.
#   test/golden/golden.sh SOURCE_DIR BUILD_DIR [--update]
set -euo pipefail
src=$1 build=$2 update=${3:-}
here=$src/test/golden
sums=$here/SUMS
sim=$build/run/swarm-sim
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
actual=$scratch/SUMS
while IFS= read -r line; do
    case $line in '' | '#'*) continue ;; esac
    name=${line%% *}
    args=()
    rest=${line#"$name"}
    # An override may hold spaces (a YAML flow list): each starts with a key and '='.
    while read -r override; do
        [ -n "$override" ] && args+=(--set "$override")
    done < <(sed -E 's/ ([a-z_.]+=)/\n\1/g' <<<"$rest")
    if ! "$sim" "${args[@]}" --run-dir "$scratch/$name" --no-picture >"$scratch/$name.out" 2>&1; then
        echo "golden: swarm-sim failed on run '$name':" >&2
        cat "$scratch/$name.out" >&2
        exit 1
    fi
    # A run's id is per launch: run-id is left out, and a block store is summed after its header,
    # which holds that id (node/chain_files/block_store.hpp).
    (
        cd "$scratch"
        find "$name" -type f ! -path "$name/run-id" | LC_ALL=C sort | while IFS= read -r file; do
            case $file in
            */chain/*.blocks) echo "$(tail -c +61 "$file" | sha256sum | cut -d' ' -f1)  $file (records)" ;;
            *) sha256sum "$file" ;;
            esac
        done
    ) >>"$actual"
done <"$here/runs.txt"
if [ "$update" = --update ]; then
    cp "$actual" "$sums"
    echo "golden: $(wc -l <"$sums") sums written to $sums"
    exit 0
fi
if ! diff -u "$sums" "$actual" >"$scratch/diff"; then
    echo "golden: these files of swarm-sim's runs are no longer the golden bytes (- golden, + now):" >&2
    grep '^[-+][0-9a-f]' "$scratch/diff" >&2
    exit 1
fi
echo "golden: $(wc -l <"$sums") files of $(grep -cvE '^(#|$)' "$here/runs.txt") runs are byte-identical"
