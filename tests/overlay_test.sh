#!/usr/bin/env bash
# The demo's overlay, split view and error map under Xvfb, validation on: a screenshot with the
# overlay differs from the plain one only inside the overlay's rectangle (and there it differs);
# each part of a split-view screenshot equals the headless render of that mode at the part's size
# and the same time (outside its label); the error map the demo shows equals `render --error-map`
# of the same frame, and the demo kept drawing while the reference was ray-cast.
set -u
motorka=$1
imgdiff=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export XDG_CACHE_HOME="$dir/cache"
fail() { echo "FAIL: $*"; exit 1; }
command -v xvfb-run >/dev/null || fail "xvfb-run is missing (tools/setup.sh installs xvfb)"
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }
exact=(--per-channel 0 --max-off 0 --max-mean 0)
demo() {  # demo NAME ARGS...: a validated demo run, its stdout in $dir/NAME.out
  local name=$1
  shift
  xvfb "$motorka" --validation demo "$@" >"$dir/$name.out" 2>"$dir/$name.err" || { cat "$dir/$name.out" "$dir/$name.err"; fail "demo $*"; }
  [ -s "$dir/$name.err" ] && { cat "$dir/$name.err"; fail "demo $* printed on stderr (validation messages?)"; }
  return 0
}
overlay_rects() { sed -nE 's/^overlay: (.*)/\1/p' "$dir/$1.out"; }
last_time() { sed -nE 's/^demo: .*last at t = ([0-9.]+) s.*/\1/p' "$dir/$1.out"; }

# The overlay: only its rectangle changes.
demo plain --frames 12 --tess 8 --size 640x480 --screenshot "$dir/plain.png"
demo hud --hud --frames 12 --tess 8 --size 640x480 --screenshot "$dir/hud.png"
rect=$(overlay_rects hud)
[[ "$rect" =~ ^[0-9]+,[0-9]+,[0-9]+,[0-9]+$ ]] || fail "the overlay's rectangle is not reported ($rect)"
"$imgdiff" "$dir/hud.png" "$dir/plain.png" --ignore "$rect" "${exact[@]}" || fail "the overlay changed pixels outside $rect"
"$imgdiff" "$dir/hud.png" "$dir/plain.png" --crop "$rect" --crop-expected "$rect" >/dev/null &&
  fail "the overlay's rectangle shows no overlay"
[ -z "$(overlay_rects plain)" ] || fail "a plain demo made an overlay"

# Split view: each part is the headless render of its mode. The parts are drawn into one frame at
# their viewports' offsets, which changes the interpolation's last rounding in a few pixels: one
# step of 1/255 in at most 0.02% of a part's pixels.
near=(--per-channel 1 --max-off 0.0002 --max-mean 0.01)
demo split --split gouraud,phong --frames 6 --tess 8 --size 642x480 --screenshot "$dir/split.png"
t=$(last_time split)
IFS=';' read -r -a labels <<<"$(overlay_rects split)"
[ "${#labels[@]}" -eq 2 ] || fail "expected a label per part, got '$(overlay_rects split)'"
for i in 0 1; do
  mode=$([ $i -eq 0 ] && echo gouraud || echo phong)
  x=$((i * 322))
  "$motorka" render --scene luxo --tess 8 --shading $mode --size 320x480 --time "$t" --out "$dir/part_$mode.png" >/dev/null ||
    fail "render of the $mode part"
  IFS=, read -r lx ly lw lh <<<"${labels[$i]}"
  "$imgdiff" "$dir/split.png" "$dir/part_$mode.png" --crop "$x,0,320,480" --ignore "$((lx - x)),$ly,$lw,$lh" "${near[@]}" ||
    fail "the $mode part differs from motorka render --shading $mode at 320x480, t = $t"
done
"$imgdiff" "$dir/part_gouraud.png" "$dir/part_phong.png" >/dev/null && fail "the two modes drew the same picture"
for bad in gouraud gouraud,gouraud phong,flat; do
  xvfb "$motorka" demo --split "$bad" --frames 1 >/dev/null 2>"$dir/err" && fail "--split $bad: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "--split $bad: not one line"; }
done

# The error map (E): computed off the render loop, then shown; the same map as render --error-map.
demo errmap --scenario error-map --tess 8 --size 320x240 --screenshot "$dir/errmap.png"
line=$(grep '^error map: ' "$dir/errmap.out") || fail "the demo did not report the error map"
t=$(sed -nE 's/.*frame at t = ([0-9.e+-]+) s.*/\1/p' <<<"$line")
frames=$(sed -nE 's/^demo: ([0-9]+) frames.*/\1/p' "$dir/errmap.out")
[ "$frames" -gt 3 ] || fail "the demo drew only $frames frames while the error map was computed"
"$motorka" render --scene luxo --tess 8 --size 320x240 --time "$t" --out "$dir/f.png" --error-map "$dir/render_map.png" >"$dir/r.out" ||
  fail "render --error-map"
want=$(sed -nE 's/^error map: mean FLIP ([0-9.]+).*/\1/p' "$dir/r.out")
grep -q "mean FLIP $want " <<<"$line" || fail "the demo's mean FLIP ($line) is not render's ($want)"
"$imgdiff" "$dir/errmap.png" "$dir/render_map.png" --ignore "$(overlay_rects errmap)" "${exact[@]}" ||
  fail "the demo's error map differs from render --error-map of the same frame"
# E on a scene of the user's (the orrery: a torus, a flag, textures): the same map as render's.
orrery=$(cd "$(dirname "$0")/../scenes" && pwd)/orrery.json
demo errfile --scene "$orrery" --scenario error-map --size 320x240 --screenshot "$dir/errfile.png"
line=$(grep '^error map: ' "$dir/errfile.out") || fail "the demo did not report the orrery's error map"
t=$(sed -nE 's/.*frame at t = ([0-9.e+-]+) s.*/\1/p' <<<"$line")
"$motorka" render --scene "$orrery" --size 320x240 --time "$t" --out "$dir/fo.png" --error-map "$dir/orrery_map.png" >"$dir/ro.out" ||
  fail "render --error-map of the orrery"
want=$(sed -nE 's/^error map: mean FLIP ([0-9.]+).*/\1/p' "$dir/ro.out")
grep -q "mean FLIP $want " <<<"$line" || fail "the demo's mean FLIP of the orrery ($line) is not render's ($want)"
"$imgdiff" "$dir/errfile.png" "$dir/orrery_map.png" --ignore "$(overlay_rects errfile)" "${exact[@]}" ||
  fail "the demo's error map of the orrery differs from render --error-map of the same frame"
echo "overlay: all checks passed"
