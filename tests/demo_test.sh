#!/usr/bin/env bash
# The windowed demo under Xvfb: a scripted session (resizes to odd sizes, a minimize and restore,
# a shading switch) with the validation layer on, whose last frame must equal the headless render
# of the same scene, time, size and settings; and the one-line refusal without a display.
set -u
motorka=$1
imgdiff=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export XDG_CACHE_HOME="$dir/cache"  # the pipeline cache file goes here, not into the user's home
fail() { echo "FAIL: $*"; exit 1; }

# Without a display: one line pointing to `motorka render`, a non-zero exit.
env -u DISPLAY -u WAYLAND_DISPLAY "$motorka" demo >"$dir/out" 2>"$dir/err" && fail "demo without a display exited 0"
[ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "not one line on stderr"; }
grep -q "motorka render" "$dir/err" || fail "the message does not point to motorka render"

command -v xvfb-run >/dev/null || fail "xvfb-run is missing (tools/setup.sh installs xvfb)"
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }

# The screenshot goes through a symbolic link (followed, the link kept: image/output_file.hpp).
mkdir -p "$dir/shots"
ln -s shots/last.png "$dir/demo.png"
xvfb "$motorka" --validation demo --script --screenshot "$dir/demo.png" >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/out" "$dir/err"; fail "the scripted demo failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "the scripted demo printed on stderr (validation messages?)"; }
[ -L "$dir/demo.png" ] && [ -s "$dir/shots/last.png" ] || fail "the screenshot replaced its link instead of writing its target"
cat "$dir/out"
line=$(grep '^demo: ' "$dir/out") || fail "no summary line"
frames=$(sed -E 's/^demo: ([0-9]+) frames.*/\1/' <<<"$line")
time=$(sed -E 's/.*last at t = ([0-9.]+) s.*/\1/' <<<"$line")
size=$(sed -E 's/.* s, ([0-9]+x[0-9]+), .*/\1/' <<<"$line")
recreations=$(sed -E 's/.* ([0-9]+) swapchain recreations.*/\1/' <<<"$line")
[ "$frames" -eq 32 ] || fail "expected 32 frames, got $frames"
[ "$recreations" -ge 3 ] || fail "three resizes should remake the swapchain at least three times ($recreations)"
[ "$size" = "401x299" ] || fail "the last frame should be 401x299 after the last resize, got $size"

"$motorka" render --scene luxo --time "$time" --size "$size" --shading gouraud --out "$dir/render.png" >/dev/null \
  || fail "headless render"
"$imgdiff" "$dir/demo.png" "$dir/render.png" --per-channel 2 --max-off 0.001 --max-mean 0.1 \
  || fail "the demo's last frame differs from motorka render"

# vsync toggled as the overlay's checkbox toggles it (the script turns it off at frame 22 and on at
# 26): the swapchain is remade with another present mode and back, validation quiet.
xvfb "$motorka" -v --validation demo --script --size 320x240 >"$dir/out" 2>"$dir/err" || { cat "$dir/err"; fail "the vsync script"; }
modes=$(sed -nE 's/^motorka: swapchain [A-Z0-9_]+, ([A-Z_]+), .*\(vsync (on|off)\)$/\1 \2/p' "$dir/err" | tr '\n' ' ')
[[ "$modes" =~ ^FIFO\ on\ (MAILBOX|IMMEDIATE)\ off\ FIFO\ on\ $ ]] || { cat "$dir/err"; fail "vsync off and on: present modes '$modes'"; }
grep -q "validation message" "$dir/err" && fail "validation messages while toggling vsync"

# vsync off (MAILBOX or IMMEDIATE) and another scene, briefly.
xvfb "$motorka" --validation demo --scene gallery --vsync off --frames 5 --size 320x240 >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/err"; fail "demo --vsync off"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "demo --vsync off printed on stderr"; }

# A scene file is reloaded when it changes on disk; a bad version keeps the last good scene and
# says why (FILE:LINE:COLUMN) on stderr.
scenes=$(cd "$(dirname "$0")/../scenes" && pwd)
printf '{"objects": [{"geometry": {"surface": "sphere", "n": 0}}]}' >"$dir/broken.json"
env -u DISPLAY "$motorka" demo --scene "$dir/broken.json" >"$dir/out" 2>"$dir/err" && fail "demo of a bad file exited 0"
grep -q "^$dir/broken.json:1:[0-9]*: objects\[0\].geometry.n: " "$dir/err" || { cat "$dir/err"; fail "a bad file's demo error"; }
cp "$scenes/orrery.json" "$dir/live.json"
wait_for() {  # wait_for FILE PATTERN: up to 60 s
  for _ in $(seq 600); do grep -qE "$2" "$1" && return 0; sleep 0.1; done
  cat "$dir/live.out" "$dir/live.err"; fail "timed out waiting for '$2' in $1"
}
xvfb "$motorka" -v --validation demo --scene "$dir/live.json" --size 200x150 --frames 100000000 \
  >"$dir/live.out" 2>"$dir/live.err" &
wait_for "$dir/live.err" "scene .*live.json built"
sleep 0.5
printf '{"objects": [{"name": "a"}, {"name": "a"}]}' >"$dir/live.json"
wait_for "$dir/live.err" "^$dir/live.json:1:[0-9]+: objects\[1\]\.name: duplicate object name 'a'.*keeping the last good scene"
sed 's/"clearColor": \[0.01, 0.01, 0.03\]/"clearColor": [0.3, 0.1, 0.1]/' "$scenes/orrery.json" >"$dir/live.json"
wait_for "$dir/live.out" "^motorka: reloaded $dir/live.json"
pkill -f -- "--scene $dir/live.json"
wait
grep -q "motorka: validation" "$dir/live.err" && { cat "$dir/live.err"; fail "validation messages while reloading"; }

# With a window manager (openbox) iconifying really minimizes: the demo waits without spinning,
# draws again when restored, and survives a resize storm, all with validation on.
command -v openbox >/dev/null || fail "openbox is missing (tools/setup.sh installs it)"
with_wm() { xvfb bash -c 'openbox >/dev/null 2>&1 & wm=$!; sleep 1; "$@"; rc=$?; kill $wm; exit $rc' _ "$@"; }
with_wm "$motorka" --validation demo --scenario minimize --size 200x150 >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/out" "$dir/err"; fail "the minimize scenario failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "the minimize scenario printed on stderr (validation messages?)"; }
grep '^scenario:' "$dir/out"
cpu=$(sed -nE 's/^scenario: minimized .* \(([0-9.]+)% of a core\)$/\1/p' "$dir/out")
[ -n "$cpu" ] || fail "the window was never minimized"
awk -v c="$cpu" 'BEGIN { exit !(c <= 5.0) }' || fail "minimized, the demo used $cpu% of a core (limit 5%)"
grep -q '^scenario: drew 5 frames after the restore$' "$dir/out" || fail "no frames after the restore"

with_wm "$motorka" --validation demo --scenario resize-storm --size 200x150 >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/out" "$dir/err"; fail "the resize storm failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "the resize storm printed on stderr (validation messages?)"; }
grep '^scenario:' "$dir/out"
storm=$(sed -nE 's/^scenario: 50 resizes in ([0-9.]+) s.*/\1/p' "$dir/out")
[ -n "$storm" ] || fail "the storm did not make 50 resizes"
awk -v s="$storm" 'BEGIN { exit !(s <= 2.5) }' || fail "50 resizes took $storm s (2 s asked)"

# The error budget as the overlay's slider and the keys set it (--scenario budget: 0.01 as the
# slider sets it, ']' to 0.02, '[' back to 0.01, then V): each new budget is measured at once and
# met, and the false-colour view differs from the frame it colours.
xvfb "$motorka" --validation demo --scenario budget --size 320x240 --screenshot "$dir/budget.png" >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/out" "$dir/err"; fail "the budget scenario failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "the budget scenario printed on stderr (validation messages?)"; }
budgets=$(sed -nE 's/^error budget: ([0-9.]+), mean FLIP ([0-9.]+) measured.*/\1 \2/p' "$dir/out")
[ "$(awk '{ print $1 }' <<<"$budgets" | tr '\n' ' ')" = "0.01 0.02 0.01 " ] || { cat "$dir/out"; fail "budgets measured: '$budgets'"; }
awk '$2 > $1 { bad = 1 } END { exit bad }' <<<"$budgets" || { cat "$dir/out"; fail "a measured frame over its budget: $budgets"; }
"$motorka" render --scene luxo --time 0.36666666666666664 --size 320x240 --max-flip 0.01 --out "$dir/budget_render.png" >/dev/null \
  || fail "headless render of the budget"
"$imgdiff" "$dir/budget.png" "$dir/budget_render.png" --per-channel 2 --max-off 0.2 >/dev/null 2>&1 \
  && fail "the false-colour view looks like the frame it colours"
echo "demo budget: $(tr '\n' ';' <<<"$budgets")"

# The demo soak: 10,000 frames of LuxoGrandpa, a resize every 500; after the warm-up (frame 1000)
# live Vulkan objects stay the same and resident memory's floor grows by at most 1 MiB.
xvfb "$motorka" demo --scenario soak --size 160x120 --vsync off >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/out" "$dir/err"; fail "the demo soak failed"; }
grep -E '^scenario: frame (1000|10000):' "$dir/out"
read -r rss1 objects1 < <(sed -nE 's/^scenario: frame 1000: resident ([0-9]+) KiB, live Vulkan objects ([0-9]+),.*/\1 \2/p' "$dir/out")
read -r rss2 objects2 < <(sed -nE 's/^scenario: frame 10000: resident ([0-9]+) KiB, live Vulkan objects ([0-9]+),.*/\1 \2/p' "$dir/out")
[ -n "${rss2:-}" ] || fail "the soak did not reach frame 10000"
[ "$objects1" = "$objects2" ] || fail "live Vulkan objects went from $objects1 to $objects2"
sed -nE 's/^scenario: frame ([0-9]+): resident [0-9]+ KiB, live Vulkan objects ([0-9]+),.*/\2/p' "$dir/out" | tail -n +3 | sort -u | wc -l \
  | grep -qx 1 || fail "live Vulkan objects changed between reports after the warm-up"
if [ "${MOTORKA_SANITIZED:-0}" = 1 ]; then
  echo "demo soak: resident memory not bounded in a sanitizer build (ASan keeps freed memory)"
else
  # A leak raises the floor: the least resident size of the reports in frames 5500-10000 against
  # that of frames 1000-5000. Single reports swing by about a megabyte on a loaded machine (the
  # driver's scratch memory of the frame in flight), so neither end alone is the measure.
  floors=$(sed -nE 's/^scenario: frame ([0-9]+): resident ([0-9]+) KiB.*/\1 \2/p' "$dir/out" \
    | awk '$1 >= 1000 && $1 <= 5000 { a = (a == "" || $2 < a) ? $2 : a } $1 >= 5500 { b = (b == "" || $2 < b) ? $2 : b } END { print a, b }')
  read -r low1 low2 <<<"$floors"
  [ -n "${low2:-}" ] || fail "the soak's reports are missing"
  [ $((low2 - low1)) -le 1024 ] || fail "resident memory's floor grew by $((low2 - low1)) KiB after the warm-up ($low1 -> $low2 KiB)"
fi
echo "demo soak: resident memory $rss1 -> $rss2 KiB, live Vulkan objects $objects1 -> $objects2"
echo "demo: all checks passed"
