#!/usr/bin/env bash
# The command line as a user meets it: help, version, clear one-line errors, a real PNG.
set -u
motorka=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export XDG_CACHE_HOME="$dir/cache"  # the pipeline cache file goes here, not into the user's home
fail() { echo "FAIL: $*"; exit 1; }

"$motorka" --help | grep -q 'render' || fail "--help does not list render"
"$motorka" render --help | grep -q -- '--size' || fail "render --help does not list --size"
"$motorka" --version | grep -qE '^motorka [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version"

expect_error() {  # expect_error WHAT ARGS...: non-zero exit, exactly one line on stderr, no stdout
  local what=$1; shift
  "$motorka" "$@" >"$dir/out" 2>"$dir/err" && fail "$what: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "$what: not one line on stderr"; }
  grep -q '^motorka: error: ' "$dir/err" || fail "$what: message does not start with 'motorka: error: '"
  [ -s "$dir/out" ] && fail "$what: wrote to stdout"
  return 0
}
expect_error "unknown option" render --bogus
expect_error "no subcommand"
expect_error "size 0" render --size 0x10 --out "$dir/a.png"
expect_error "negative size" render --size -4x10 --out "$dir/a.png"
expect_error "huge size" render --size 100000x10 --out "$dir/a.png"
expect_error "not a size" render --size big --out "$dir/a.png"
expect_error "unwritable path" render --size 8x8 --out "$dir/no/such/dir/a.png"
expect_error "missing device" --device no-such-gpu render --size 8x8 --out "$dir/a.png"
[ -e "$dir/a.png" ] && fail "a failed render left an output file"

MOTORKA_VALIDATION=1 "$motorka" render --size 333x199 --out "$dir/slice.png" >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/err"; fail "render failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "render printed on stderr (validation messages?)"; }
grep -q "slice.png" "$dir/out" || fail "render does not say where it wrote"
header=$(od -An -tx1 -N24 "$dir/slice.png" | tr -d ' \n')
[ "${header:0:16}" = "89504e470d0a1a0a" ] || fail "not a PNG"
[ "$((16#${header:32:8}))x$((16#${header:40:8}))" = "333x199" ] || fail "PNG size is not 333x199"
ls "$dir" | grep -q tmp && fail "a temporary file was left behind"

# Scenes, shading modes and the CLI's checks of them.
expect_error "unknown scene" render --scene teapot --out "$dir/a.png"
expect_error "unknown shading" render --shading flat --out "$dir/a.png"
expect_error "bad frames" render --frames 5:2 --out "$dir/f_%d.png"
expect_error "frames without a pattern" render --frames 0:2 --out "$dir/f.png"
expect_error "missing mesh" render --scene gallery --mesh "$dir/none.obj" --size 8x8 --out "$dir/a.png"
expect_error "mesh outside the gallery" render --scene luxo --mesh "$dir/none.obj" --out "$dir/a.png"
expect_error "nan time" render --time nan --out "$dir/a.png"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' >"$dir/bad.obj"
expect_error "malformed mesh" render --scene gallery --mesh "$dir/bad.obj" --size 8x8 --out "$dir/a.png"
grep -q "bad.obj" "$dir/err" || fail "the mesh error does not name the file"
[ -e "$dir/a.png" ] && fail "a failed render left an output file"

for shading in gouraud phong npr; do
  "$motorka" render --scene luxo --shading $shading --tess 8 --size 64x48 --out "$dir/luxo_$shading.png" >/dev/null \
    || fail "luxo $shading"
done
cmp -s "$dir/luxo_phong.png" "$dir/luxo_gouraud.png" && fail "phong and gouraud frames are identical"

# Visibility, blending and shadow options.
for opts in "--shadows none" "--shadows planar" "--shadows map" "--lamp-shadow map" "--glass" "--depth standard"; do
  MOTORKA_VALIDATION=1 "$motorka" render --tess 8 --size 64x48 $opts --out "$dir/opt.png" >/dev/null 2>"$dir/err" \
    || { cat "$dir/err"; fail "render $opts"; }
  [ -s "$dir/err" ] && { cat "$dir/err"; fail "render $opts printed on stderr"; }
done
"$motorka" render --tess 8 --size 64x48 --shadows none --out "$dir/none.png" >/dev/null
"$motorka" render --tess 8 --size 64x48 --shadows map --out "$dir/map.png" >/dev/null
cmp -s "$dir/none.png" "$dir/map.png" && fail "--shadows map draws no shadow"
expect_error "bad shadows" render --shadows soft --out "$dir/a.png"
# The maps' size: the rule's (1 texel per screen pixel along a line, at least 384, at most 1024),
# another density, or a fixed size; -v prints it. Fewer texels are farther from the exact shadow.
map_size() {
  "$motorka" --verbose render --tess 8 --size 640x480 "$@" --out "$dir/s.png" 2>&1 >/dev/null \
    | sed -n 's/.*drawn (\([0-9]*\)x[0-9]* texels.*/\1/p' | head -1
}
rule=$(map_size); denser=$(map_size --shadow-density 2); sparse=$(map_size --shadow-density 0.25)
[ -n "$rule" ] && [ "$rule" -gt 384 ] && [ "$rule" -lt 1024 ] || fail "640x480 map size by the rule: '$rule'"
[ -n "$denser" ] && [ "$denser" -gt "$rule" ] || fail "--shadow-density 2 gives $denser texels against $rule"
[ "$sparse" = 384 ] || fail "--shadow-density 0.25 gives $sparse texels, not the floor 384"
[ "$(map_size --shadow-density 16)" = 1024 ] || fail "--shadow-density 16 is not capped at 1024"
[ "$(map_size --shadow-map-size 200)" = 200 ] || fail "--shadow-map-size 200 does not fix the size"
# The depth pass draws LuxoGrandpa's casters as coarse as the map allows: fewer triangles, and
# as close to the exact frame as with --full-casters (within 3%).
caster_triangles() {
  "$motorka" --verbose render --size 320x240 --time 1.5 "$@" --out "$dir/c.png" --error-map "$dir/ce.png" 2>&1 \
    | sed -n 's/.*casters, \([0-9]*\) triangles.*/\1/p; s/.*mean FLIP \([0-9.]*\).*/flip \1/p' | tr '\n' ' '
}
read -r coarse_casters _ coarse_flip <<<"$(caster_triangles)"
read -r full_casters _ full_flip <<<"$(caster_triangles --full-casters)"
[ -n "$coarse_casters" ] && [ -n "$full_casters" ] && [ "$coarse_casters" -lt "$full_casters" ] \
  || fail "coarse casters draw $coarse_casters triangles against $full_casters with --full-casters"
awk -v c="$coarse_flip" -v f="$full_flip" 'BEGIN { exit !(f > 0 && c < 1.03 * f) }' \
  || fail "coarse casters' frame (FLIP $coarse_flip) is farther from the exact one than --full-casters' ($full_flip)"
flip_of() {
  "$motorka" render --tess 16 --size 160x120 --time 2.5 "$@" --out "$dir/s.png" --error-map "$dir/e.png" \
    | sed -n 's/.*mean FLIP \([0-9.]*\).*/\1/p'
}
coarse=$(flip_of --shadow-map-size 48); fine=$(flip_of --shadow-map-size 1024)
awk -v c="$coarse" -v f="$fine" 'BEGIN { exit !(c > 1.1 * f && f > 0) }' \
  || fail "a 48-texel map (FLIP $coarse) is not farther from the exact frame than a 1024 one ($fine)"
expect_error "zero shadow density" render --shadow-density 0 --out "$dir/a.png"
expect_error "negative shadow map size" render --shadow-map-size -1 --out "$dir/a.png"
expect_error "huge shadow map size" render --shadow-map-size 100000 --out "$dir/a.png"
expect_error "shadows outside luxo" render --scene slice --shadows planar --out "$dir/a.png"

# A sequence: frames are independent, so frame 3 at 10 fps is the frame at t = 0.3 s.
"$motorka" render --scene luxo --tess 8 --size 64x48 --frames 2:5 --fps 10 --out "$dir/seq_%03d.png" >/dev/null 2>&1 \
  || fail "frame sequence"
for f in 002 003 004; do [ -s "$dir/seq_$f.png" ] || fail "frame $f missing"; done
[ -e "$dir/seq_001.png" ] || [ -e "$dir/seq_005.png" ] && fail "frames outside A:B were written"
"$motorka" render --scene luxo --tess 8 --size 64x48 --time 0.3 --out "$dir/t03.png" >/dev/null || fail "--time"
cmp -s "$dir/seq_003.png" "$dir/t03.png" || fail "frame 3 at 10 fps differs from --time 0.3"
cmp -s "$dir/seq_002.png" "$dir/seq_003.png" && fail "consecutive frames are identical: nothing moves"
# Faults: no Vulkan driver, bad images, non-finite numbers.
VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json expect_error "no driver" render --size 8x8 --out "$dir/a.png"
grep -qi "driver\|device" "$dir/err" || fail "the no-driver error does not say so"
expect_error "missing image" render --scene gallery --texture "$dir/missing.png" --size 8x8 --out "$dir/a.png"
printf 'not a png' >"$dir/bad.png"
expect_error "malformed image" render --scene gallery --texture "$dir/bad.png" --size 8x8 --out "$dir/a.png"
expect_error "infinite time" render --time inf --out "$dir/a.png"
expect_error "nan fps" render --frames 0:2 --fps nan --out "$dir/f_%d.png"
[ -e "$dir/a.png" ] && fail "a failed render left an output file"

# Scene files (docs/scenes.md): render one, the built-in luxo is scenes/luxo.json, bad files.
scenes=$(cd "$(dirname "$0")/../scenes" && pwd)
MOTORKA_VALIDATION=1 "$motorka" render --scene "$scenes/orrery.json" --size 96x64 --time 2 --out "$dir/orrery.png" \
  >"$dir/out" 2>"$dir/err" || { cat "$dir/err"; fail "render --scene orrery.json"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "the orrery printed on stderr (validation messages?)"; }
(cd "$dir" && "$motorka" render --scene "$scenes/orrery.json" --size 32x24 >/dev/null) || fail "default output name"
[ -s "$dir/orrery.png" ] || fail "a scene file's default output is not <stem>.png"
for t in 0 3.7; do
  "$motorka" render --scene "$scenes/luxo.json" --size 96x64 --time $t --out "$dir/file.png" >/dev/null || fail "luxo.json"
  "$motorka" render --scene luxo --size 96x64 --time $t --out "$dir/builtin.png" >/dev/null || fail "luxo"
  cmp -s "$dir/file.png" "$dir/builtin.png" || fail "scenes/luxo.json and --scene luxo differ at t = $t"
done
"$motorka" render --scene "$scenes/gallery.json" --size 96x64 --time 1 --out "$dir/file.png" >/dev/null || fail "gallery.json"
"$motorka" render --scene gallery --size 96x64 --time 1 --out "$dir/builtin.png" >/dev/null || fail "gallery"
cmp -s "$dir/file.png" "$dir/builtin.png" || fail "scenes/gallery.json and --scene gallery differ"
"$motorka" render --scene "$scenes/luxo.json" --shadows none --tess 8 --size 64x48 --out "$dir/file_none.png" >/dev/null
"$motorka" render --scene luxo --shadows none --tess 8 --size 64x48 --out "$dir/luxo_none.png" >/dev/null
cmp -s "$dir/file_none.png" "$dir/luxo_none.png" || fail "--shadows and --tess do not apply to a scene file as to luxo"
expect_scene_error() {  # expect_scene_error WHAT PATTERN TEXT: one FILE:LINE:COLUMN: PATH: line, no output
  printf '%s' "$3" >"$dir/bad.json"
  "$motorka" render --scene "$dir/bad.json" --size 8x8 --out "$dir/a.png" >"$dir/out" 2>"$dir/err" && fail "$1: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "$1: not one line on stderr"; }
  grep -qE "^$dir/bad.json:[0-9]+:[0-9]+: $2" "$dir/err" || { cat "$dir/err"; fail "$1: not FILE:LINE:COLUMN: $2"; }
  [ -e "$dir/a.png" ] && fail "$1: a bad scene left an output file"
  return 0
}
expect_scene_error "malformed" "objects: syntax error" '{"objects": [1,]}'
expect_scene_error "typo" "objects\\[0\\]\\.geometry\\.surfce: unknown key 'surfce' \\(did you mean 'surface'\\?\\)" \
  '{"objects": [{"geometry": {"surfce": "sphere"}}]}'
expect_scene_error "alpha" "objects\\[0\\]\\.material\\.alpha: expected a number in \\[0, 1\\]" \
  '{"objects": [{"material": {"alpha": -0.5}}]}'
expect_scene_error "missing mesh" "objects\\[0\\]\\.geometry\\.path: no such file" \
  '{"objects": [{"geometry": {"surface": "mesh", "path": "nowhere.obj"}}]}'
expect_error "missing scene file" render --scene "$dir/none.json" --out "$dir/a.png"

# Error maps: the FLIP against the ray-cast reference, in magma, and its mean; a frame closer to
# the reference has the lower mean; only for one frame.
mean_flip() { sed -nE 's/^error map: mean FLIP ([0-9.]+).*/\1/p' "$dir/out"; }
"$motorka" render --scene slice --shading phong --tess 256 --size 160x120 --out "$dir/p.png" --error-map "$dir/p_err.png" \
  >"$dir/out" || fail "--error-map, Phong N = 256"
fine=$(mean_flip)
"$motorka" render --scene slice --shading gouraud --tess 4 --size 160x120 --out "$dir/g.png" --error-map "$dir/g_err.png" \
  >"$dir/out" || fail "--error-map, Gouraud N = 4"
coarse=$(mean_flip)
[ -n "$fine" ] && [ -n "$coarse" ] && awk -v a="$fine" -v b="$coarse" 'BEGIN { exit !(a < b) }' ||
  fail "mean FLIP of Phong N = 256 ($fine) is not below Gouraud N = 4's ($coarse)"
[ "$(od -An -tx1 -N8 "$dir/g_err.png" | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "the error map is not a PNG"
cmp -s "$dir/p_err.png" "$dir/g_err.png" && fail "two different errors gave the same map"
expect_error "error map of a sequence" render --scene slice --frames 0:2 --error-map "$dir/e.png" --out "$dir/s_%d.png"
# Every scene the renderer draws has a ground truth: the built-in ones, the bundled files, a scene
# file that includes a glTF, glTF files with textures, strips and lights, each one an error map
# with a mean FLIP, validation clean.
src=$(cd "$(dirname "$0")/.." && pwd)
for scene in luxo gallery slice "$src/scenes/orrery.json" "$src/scenes/table.gltf" "$src/tests/fuzz/corpus/gltf/everything.gltf" \
             "$src/tests/fuzz/corpus/gltf/strip_matrix.gltf"; do
  MOTORKA_VALIDATION=1 "$motorka" render --scene "$scene" --size 96x72 --out "$dir/any.png" --error-map "$dir/any_err.png" \
    >"$dir/out" 2>"$dir/err" || { cat "$dir/err"; fail "--error-map of $scene"; }
  [ -n "$(mean_flip)" ] && [ -s "$dir/any_err.png" ] || fail "--error-map of $scene: no mean FLIP or no map"
  [ -s "$dir/err" ] && { cat "$dir/err"; fail "--error-map of $scene printed on stderr"; }
  rm -f "$dir/any_err.png"
done

# glTF: a .glb and a .gltf (the fuzz seeds: lights, a camera, a texture, a strip) render validation
# clean; --shadows map gives their lights shadow views; a bad one is one line and no file.
gltf=$(cd "$(dirname "$0")/fuzz/corpus/gltf" && pwd)
for f in everything.glb everything.gltf strip_matrix.gltf; do
  MOTORKA_VALIDATION=1 "$motorka" render --scene "$gltf/$f" --size 64x48 --out "$dir/gltf.png" >"$dir/out" 2>"$dir/err" ||
    { cat "$dir/err"; fail "render --scene $f"; }
  [ -s "$dir/err" ] && { cat "$dir/err"; fail "$f printed on stderr"; }
  [ -s "$dir/gltf.png" ] || fail "$f: no picture"
done
MOTORKA_VALIDATION=1 "$motorka" --verbose render --scene "$gltf/lamp.glb" --shadows map --size 64x48 --out "$dir/gltf.png" \
  >/dev/null 2>"$dir/err" || { cat "$dir/err"; fail "a glTF scene with --shadows map"; }
grep -qE "shadow views [1-9]" "$dir/err" || { cat "$dir/err"; fail "--shadows map drew no shadow view for the glTF's lights"; }
head -c 300 "$gltf/everything.glb" >"$dir/cut.glb"
"$motorka" render --scene "$dir/cut.glb" --size 8x8 --out "$dir/b.png" >"$dir/out" 2>"$dir/err" && fail "a cut .glb: exit 0"
[ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "cut.glb: " "$dir/err" || { cat "$dir/err"; fail "a cut .glb: not one line naming it"; }
[ -e "$dir/b.png" ] && fail "a bad glTF left an output file"
echo "cli: all checks passed"
