#!/usr/bin/env bash
# The picture of a run (launch/picture.py, which swarm-sim runs at its end): a page with one
# robot element, id and heading per robot, the fire and result.json's milestones, a PNG at each
# milestone, and the timeline plot. No DDS.
#   test/system/picture_test.sh SOURCE_DIR BUILD_DIR
#   test/system/picture_test.sh SOURCE_DIR BUILD_DIR page CLIENTS
#     the page in headless Chromium (Debian's, driven by puppeteer-core from npm, installed into
#     CLIENTS by test/clients/install.sh): moving the slider redraws the robots, their headings
#     and labels, the clock and the fire; play turns into pause and back. Skips (77) without the
#     clients.
set -euo pipefail
src=$1 build=$2 mode=${3:-files}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/picture-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The default scenario (21 robots), long enough for the fire to go out (at 76.1 s with seed 1).
"$build/run/swarm-sim" --set clock.duration=100 --run-dir "$tmp/run" 2>"$tmp/sim.err" ||
    fail "swarm-sim failed: $(cat "$tmp/sim.err")"
page=$tmp/run/picture.html
[ -s "$page" ] || fail "no picture.html: $(cat "$tmp/sim.err")"
if [ "$mode" = page ]; then
    clients=$4
    [ ! -e "$clients/SKIP" ] || { echo "SKIP: $(cat "$clients/SKIP")"; exit 77; }
    command -v chromium >/dev/null || fail "no chromium (launch/build.sh installs it)"
    node "$clients/picture_page.mjs" "$page" >"$tmp/page.json" || fail "headless chromium: $(cat "$tmp/page.json")"
    /usr/bin/python3 - "$tmp/page.json" <<'EOF' || fail "the page does not answer: $(cat "$tmp/page.json")"
import json, sys
p = json.load(open(sys.argv[1]))
start, end, playing, paused = p["start"], p["end"], p["playing"], p["paused"]
assert not p["errors"], p["errors"]
assert start["time"] == "t 0.0 s (tick 0)" and start["slider"] == 0 and start["fire"] == "burning", start
assert end["slider"] == end["last"] > 0 and end["time"].startswith("t 99.9 s"), end
for key in ("robot", "heading", "label"):
    assert end[key] != start[key], f"the slider did not move the robot's {key}"
assert end["fire"] == "out", "the fire went out at 76.1 s"
assert (start["play"], playing["play"], paused["play"]) == ("play", "pause", "play"), (playing, paused)
print("page:", start["time"], "->", end["time"], "; play -> pause -> play")
EOF
    echo "picture_test page: ok"
    exit 0
fi
robots=$(grep -o '<circle class="robot" data-robot="[0-9]*"' "$page" | sort -u | wc -l)
[ "$robots" -eq 21 ] || fail "picture.html has $robots robot elements, not 21"
grep -q '<circle id="fire" class="burning"' "$page" || fail "picture.html has no burning fire at the start"
grep -q '<rect id="walls"' "$page" || fail "picture.html has no walls"
grep -q '"fireOut":761' "$page" || fail "picture.html does not know the fire went out at tick 761"
# Each robot has its id and its heading; the milestones of result.json (written by swarm-metrics
# before the picture) are listed, t_a1 to t_s3.
for element in '<line class="heading" data-robot=' '<text class="robot-id" data-robot='; do
    n=$(grep -o "$element\"[0-9]*\"" "$page" | sort -u | wc -l)
    [ "$n" -eq 21 ] || fail "picture.html has $n of $element, not 21"
done
for m in t_a1 t_a2 t_a3 t_s1 t_s2 t_s3; do
    grep -q "<span class=\"result\">$m [0-9.]* s</span>" "$page" || fail "picture.html lists no $m of result.json"
done
# Labels of milestones closer than 3 % of the timeline's span take the next level down.
PYTHONPATH=$src/launch /usr/bin/python3 -c '
import picture
assert picture.label_levels([0.6, 40.4, 74.3, 74.7, 76.0], 100) == [0, 0, 0, 1, 2]
assert picture.label_levels([10, 11, 12, 13], 100) == [0, 1, 2, 0]' || fail "label_levels"
for f in 00-start 01-fire-reported 02-switch-block-held 04-ready-block-held fire-out end; do
    ls "$tmp/run/frames/"*"$f.png" >/dev/null 2>&1 || fail "no frame $f: $(ls "$tmp/run/frames")"
done
file_type=$(head -c 8 "$tmp/run/timeline.png" | od -An -c | tr -d ' ')
[ "$file_type" = '211PNG\r\n032\n' ] || fail "timeline.png is not a PNG ($file_type)"
# Misuse and failures end in one line and an exit code, never a traceback (issue 24).
picture() { rc=0; /usr/bin/python3 "$src/launch/picture.py" "$@" >"$tmp/p.out" 2>"$tmp/p.err" || rc=$?; }
expect() { # expect RC NEEDLE SENTENCE
    [ "$rc" -eq "$1" ] && grep -qF -- "$2" "$tmp/p.err" && ! grep -q Traceback "$tmp/p.err" ||
        fail "$3: exit $rc, $(cat "$tmp/p.err")"
}
picture
expect 2 "picture.py: takes one RUN_DIR" "picture.py with no argument"
[ ! -s "$tmp/p.out" ] || fail "picture.py's usage error went to stdout"
picture --frob
expect 2 "picture.py: unknown option --frob" "picture.py --frob"
picture --help
[ "$rc" -eq 0 ] && grep -q '^A picture of one run' "$tmp/p.out" || fail "picture.py --help: exit $rc"
cp -r "$tmp/run" "$tmp/bad"
echo "clock: [unclosed" >"$tmp/bad/config.yaml"
picture "$tmp/bad"
expect 1 "cannot read the run: config.yaml is not YAML" "a bad config.yaml"
echo "42" >"$tmp/bad/config.yaml"
picture "$tmp/bad"
expect 1 "config.yaml is not a run's config" "a config.yaml that is not a mapping"
# A write that fails (here PATH.tmp is a directory; a full disk fails the same way, midway)
# leaves the page it replaces whole.
before=$(md5sum <"$page")
mkdir "$page.tmp"
picture "$tmp/run"
expect 1 "cannot write $page.tmp: Is a directory" "a page that cannot be written"
[ "$(md5sum <"$page")" = "$before" ] || fail "a failed write changed picture.html"
rmdir "$page.tmp"
# --no-picture leaves it out (launch/sweep.sh's runs).
"$build/run/swarm-sim" --set clock.duration=1 --run-dir "$tmp/bare" --no-picture 2>/dev/null
[ ! -e "$tmp/bare/picture.html" ] || fail "--no-picture drew a picture"
echo "picture_test: ok"
