#!/usr/bin/env bash
# `motorka bench --quick` as a smoke test: every file is written and the values are sane (Phong's
# error falls as N grows, Gouraud loses more of the highlight than Phong at low N); and the peer
# workload runs on a mesh.
set -u
motorka=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export XDG_CACHE_HOME="$dir/cache"  # the pipeline cache file goes here, not into the user's home
fail() { echo "FAIL: $*"; exit 1; }

"$motorka" bench --quick --error-maps --out "$dir/bench" >"$dir/out" 2>"$dir/err" || { cat "$dir/err"; fail "bench --quick failed"; }
for f in results.csv results.json results.md engine_costs.json pareto_sphere.png pareto_luxo.png; do
  [ -s "$dir/bench/$f" ] || fail "$f is missing"
done
grep -q "ETA" "$dir/err" || fail "no progress with an ETA on stderr"
csv="$dir/bench/results.csv"
head -1 "$csv" | grep -q "gpu_ms_median" || fail "the CSV has no header"
[ "$(($(wc -l <"$csv") - 1))" -eq 39 ] || fail "expected 39 configurations"
grep -q "E=0.5" "$dir/bench/results.md" || fail "no adaptive (target error) rows in the report"
python3 -c 'import json, sys; g = json.load(open(sys.argv[1]))["ground_truth"]; sys.exit(not (g["trace_ms"] > 0 and g["flip_ms"] > 0 and g["triangles"] > 1000))' \
  "$dir/bench/engine_costs.json" || fail "engine_costs.json: no ground truth cost"
grep -q "the ground truth of one frame" "$dir/bench/results.md" || fail "the report does not give the ground truth's cost"
[ "$(ls "$dir/bench"/error_*.png | wc -l)" -eq 39 ] || fail "--error-maps did not write one map per configuration"
[ -s "$dir/bench/error_luxo_phong_16_320x240_none_cone.png" ] || fail "no error map named after its configuration"

# value SCENE SHADING N COLUMN: one number from the main sweep (no second-light shadows, lamp cone)
value() {
  awk -F, -v scene="$1" -v mode="$2" -v n="$3" -v col="$4" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    $1 == scene && $2 == mode && $3 == n && $5 == "none" && $6 == "cone" { print $c; exit }' "$csv"
}
less() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 < b + 0) }'; }
for scene in sphere luxo; do
  f4=$(value $scene phong 4 flip) f16=$(value $scene phong 16 flip) f64=$(value $scene phong 64 flip)
  [ -n "$f4" ] && [ -n "$f64" ] || fail "no Phong rows for $scene"
  less "$f16" "$f4" && less "$f64" "$f16" || fail "$scene: Phong's FLIP does not fall with N ($f4, $f16, $f64)"
  g=$(value $scene phong 64 gpu_ms_median)
  less 0 "$g" || fail "$scene: no GPU time ($g)"
done
gl=$(value sphere gouraud 4 peak_loss) pl=$(value sphere phong 4 peak_loss)
less "$pl" "$gl" || fail "Gouraud's highlight loss ($gl) does not exceed Phong's ($pl) at N = 4"
grep -q '"lp_num_threads"' "$dir/bench/results.json" || fail "the JSON rows lack LP_NUM_THREADS"
grep -q "llvmpipe\|Mesa" "$dir/bench/results.md" || fail "the report does not name the device and driver"

# Only some of LuxoGrandpa's shadow rows, no adaptive rows, no engine costs: what a profile of one
# technique against no shadows needs (docs/performance.md).
"$motorka" bench --scenes luxo --modes phong --tessellations 16 --sizes 160x120 --shadows map,none --lamp-shadows cone \
  --no-adaptive --no-engine-costs --frames 4 --rounds 2 --out "$dir/only" >"$dir/only.out" 2>"$dir/only.err" \
  || { cat "$dir/only.err"; fail "bench with --shadows, --lamp-shadows, --no-adaptive, --no-engine-costs failed"; }
rows=$(tail -n +2 "$dir/only/results.csv" | cut -d, -f1-6 | sort | tr '\n' ' ')
[ "$rows" = "luxo,phong,16,160x120,map,cone luxo,phong,16,160x120,none,cone " ] || fail "selected rows: $rows"
[ ! -e "$dir/only/engine_costs.json" ] || fail "--no-engine-costs still wrote engine_costs.json"
# The map's own trade: rows at other densities, labelled, with the error falling as the maps get
# finer (0.25 texels per pixel gives the floor's 384 texels at 320x240, 4 the cap's 1024).
"$motorka" bench --scenes luxo --modes phong --tessellations 16 --sizes 320x240 --shadows map --lamp-shadows cone \
  --shadow-densities 0.25,4 --no-adaptive --no-engine-costs --frames 4 --rounds 1 --error-maps --out "$dir/dens" \
  >"$dir/dens.out" 2>"$dir/dens.err" || { cat "$dir/dens.err"; fail "bench --shadow-densities failed"; }
dcsv="$dir/dens/results.csv"
# The columns by name; those after the quoted device and driver (which hold a comma) from the end.
density_flip() { awk -F, -v d="$1" 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "flip") f = i; if ($i == "shadow_density") s = NF - i } next }
  $5 == "map" && $(NF - s) == d { print $f; exit }' "$dcsv"; }
coarse=$(density_flip 0.25) rule=$(density_flip 1) fine=$(density_flip 4)
[ -n "$coarse" ] && [ -n "$rule" ] && [ -n "$fine" ] || fail "no map rows at densities 0.25, 1 and 4: $(cat "$dcsv")"
less "$fine" "$coarse" || fail "density 4 (FLIP $fine) is not closer to the exact frame than 0.25 ($coarse)"
grep -q "map (density 4)" "$dir/dens/results.md" || fail "the report does not label the density rows"
[ -s "$dir/dens/error_luxo_phong_16_320x240_map_cone_density0.25.png" ] || fail "no error map of its own for a density row"
"$motorka" bench --shadow-densities 0 --out "$dir/bad" >/dev/null 2>"$dir/bad.err" && fail "--shadow-densities 0 was accepted"
[ "$(wc -l <"$dir/bad.err")" -eq 1 ] || fail "--shadow-densities 0: not one line: $(cat "$dir/bad.err")"
"$motorka" bench --shadows cube --out "$dir/bad" >/dev/null 2>"$dir/bad.err" && fail "--shadows cube was accepted"
[ "$(wc -l <"$dir/bad.err")" -eq 1 ] || fail "--shadows cube: not one line: $(cat "$dir/bad.err")"

# Budget rows (--budgets): planned per scene for each mean FLIP, within it, and compared with the
# cheapest uniform row of the run within it; the max_flip column is empty for the other rows.
"$motorka" bench --scenes luxo --modes gouraud,phong --tessellations 8,16,32,64 --sizes 160x120 --budgets 0.02,0.005 \
  --no-adaptive --no-engine-costs --frames 4 --rounds 1 --out "$dir/budget" >"$dir/budget.out" 2>"$dir/budget.err" \
  || { cat "$dir/budget.err"; fail "bench --budgets failed"; }
bcsv="$dir/budget/results.csv"
python3 - "$bcsv" <<'PY' || fail "budget rows: $(grep budget "$bcsv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
budget = [r for r in rows if r["shading"] == "budget"]
assert len(budget) == 2, f"{len(budget)} budget rows"
assert all(r["max_flip"] == "" for r in rows if r["shading"] != "budget"), "max_flip set on another row"
for r in budget:
    assert float(r["flip"]) <= float(r["max_flip"]), f"FLIP {r['flip']} over {r['max_flip']}"
    assert float(r["predicted_flip"]) > 0 and float(r["plan_s"]) > 0, r
    assert r["adaptive_choice"].count("=") >= 8, r["adaptive_choice"]  # every object's choice
PY
grep -q '^budget luxo 160x120 E=0.02: mean FLIP [0-9.]* (.* predicted), .* ms against .* ms of \(gouraud\|phong\) N=[0-9]*' "$dir/budget.out" \
  || fail "no comparison line for E=0.02: $(cat "$dir/budget.out")"
grep -q "## Error budget" "$dir/budget/results.md" || fail "results.md has no budget section"
grep -q '"max_flip": 0.005' "$dir/budget/results.json" || fail "results.json lacks the budget"
[ -s "$dir/budget/frame_luxo_budget_F=0.005_160x120_none_cone.png" ] || fail "no frame of its own for a budget row"

# The user's own scenes: a scene file and a glTF beside a built-in one, each with its rows and its
# Pareto plot; the glTF (meshes only) at its own geometry; NPR measured against the exact toon
# rule, so that its error falls with N as Phong's does.
src=$(cd "$(dirname "$0")/.." && pwd)
"$motorka" bench --scenes "$src/scenes/orrery.json,$src/scenes/table.gltf,gallery" --quick --no-adaptive --no-engine-costs \
  --frames 2 --out "$dir/user" >"$dir/user.out" 2>"$dir/user.err" || { cat "$dir/user.err"; fail "bench --scenes with files failed"; }
for f in pareto_orrery.png pareto_table.png pareto_gallery.png; do [ -s "$dir/user/$f" ] || fail "bench --scenes: no $f"; done
ucsv="$dir/user/results.csv"
[ "$(grep -c '^orrery,' "$ucsv")" -eq 9 ] || fail "orrery: expected 9 rows (3 modes x N = 4, 16, 64)"
[ "$(grep -c '^table,' "$ucsv")" -eq 6 ] || fail "table.gltf: expected 6 rows (4 modes at its own geometry, gouraud and phong against pbr)"
[ "$(grep -c '^gallery,' "$ucsv")" -eq 9 ] || fail "gallery: expected 9 rows"
csv="$ucsv"
for scene in orrery gallery; do
  for mode in phong npr; do
    f4=$(value $scene $mode 4 flip) f64=$(value $scene $mode 64 flip)
    [ -n "$f4" ] && [ -n "$f64" ] && less "$f64" "$f4" || fail "$scene $mode: FLIP does not fall from N = 4 ($f4) to 64 ($f64)"
  done
done
table=$(awk -F, '$1 == "table" && $2 == "phong" { print $18; exit }' "$ucsv")
less "$table" 0.001 || fail "table.gltf, Phong: mean FLIP $table, not below 0.001 (only silhouettes may differ)"
# pbr against its own exact reference, and the course's Phong against the authored pbr one: what
# Blinn-Phong costs in error on this model is far above what drawing it costs.
pbr=$(awk -F, '$1 == "table" && $2 == "pbr" { print $18; exit }' "$ucsv")
course=$(awk -F, '$1 == "table" && $2 == "phong_vs_pbr" { print $18; exit }' "$ucsv")
less "$pbr" 0.001 || fail "table.gltf, pbr: mean FLIP $pbr, not below 0.001"
less "$(awk -v p="$pbr" 'BEGIN { print 10 * p + 0.001 }')" "$course" || fail "table.gltf: Phong against pbr ($course) not clearly above pbr's own error ($pbr)"
[ -s "$dir/user/reference_table_320x240_none_cone_pbr.png" ] || fail "no pbr reference for table.gltf"
"$motorka" bench --scenes nowhere.json --out "$dir/bad" >/dev/null 2>"$dir/bad.err" && fail "--scenes nowhere.json was accepted"
[ "$(wc -l <"$dir/bad.err")" -eq 1 ] && grep -q "nowhere.json" "$dir/bad.err" || fail "--scenes nowhere.json: $(cat "$dir/bad.err")"
mkdir -p "$dir/other_dir" && cp "$src/scenes/orrery.json" "$dir/other_dir/"
"$motorka" bench --scenes "$src/scenes/orrery.json,$dir/other_dir/orrery.json" --out "$dir/bad" >/dev/null 2>"$dir/bad.err" &&
  fail "two scenes of one name were accepted"
grep -q "share the name 'orrery'" "$dir/bad.err" || fail "two scenes of one name: $(cat "$dir/bad.err")"

# bench --compare: a run against itself marks nothing; against a run at eight times the
# tessellations (paired in plan order, no configuration being in both) every row is slower, and
# --fail-if-slower then fails; a configuration in one run only is listed, not compared. Eight
# times the N (64 times the triangles), and the test runs alone (RUN_SERIAL): the slowdown must
# stand out of what a sanitized test beside it on the same two cores does to a small frame's time.
common=(--scenes sphere --modes phong --sizes 160x120 --no-adaptive --no-engine-costs --frames 30 --rounds 1 --warm-up 2)
"$motorka" bench "${common[@]}" --tessellations 32,64 --out "$dir/base" >/dev/null 2>&1 || fail "the base run"
"$motorka" bench "${common[@]}" --tessellations 256,512 --out "$dir/double" >/dev/null 2>&1 || fail "the run at eight times the N"
"$motorka" bench "${common[@]}" --tessellations 32 --out "$dir/one" >/dev/null 2>&1 || fail "the one-row run"
"$motorka" bench --compare "$dir/base" "$dir/base" --out "$dir/self" --fail-if-slower 0 >"$dir/self.out" ||
  { cat "$dir/self.out"; fail "a run against itself failed --fail-if-slower 0"; }
grep -q "compared 2 configurations: 0 faster, 0 slower, 2 within the noise" "$dir/self.out" || { cat "$dir/self.out"; fail "self comparison"; }
[ -s "$dir/self/compare.md" ] && grep -q '<table>' "$dir/self/compare.html" || fail "compare.md or compare.html missing"
"$motorka" bench --compare "$dir/base" "$dir/double" --out "$dir/twice" >"$dir/twice.out" || fail "comparing with the run at eight times the N"
grep -q "paired in plan order" "$dir/twice.out" || fail "the run at eight times the N was not paired in plan order"
[ "$(grep -c ' slower$' "$dir/twice.out")" -eq 2 ] || { cat "$dir/twice.out"; fail "not both rows slower at eight times the N"; }
grep -q '| \*\*slower\*\* |' "$dir/twice/compare.md" || fail "compare.md does not mark the slower rows"
"$motorka" bench --compare "$dir/base" "$dir/double" --out "$dir/twice" --fail-if-slower 10 >/dev/null 2>"$dir/twice.err" &&
  fail "--fail-if-slower 10 passed rows at eight times the N"
grep -q "slower beyond the noise by more than 10%" "$dir/twice.err" || fail "--fail-if-slower: $(cat "$dir/twice.err")"
"$motorka" bench --compare "$dir/base" "$dir/one" --out "$dir/partial" >"$dir/partial.out" || fail "comparing with a one-row run"
grep -q "compared 1 configurations" "$dir/partial.out" && grep -q "not compared: sphere,phong,64,.*only in" "$dir/partial.out" ||
  { cat "$dir/partial.out"; fail "a configuration in one run only is not listed"; }
cp -r "$dir/base" "$dir/elsewhere" && sed -i 's/"device": "[^"]*"/"device": "another GPU"/' "$dir/elsewhere/results.json"
"$motorka" bench --compare "$dir/base" "$dir/elsewhere" --out "$dir/machines" >/dev/null 2>"$dir/machines.err" || fail "comparing two devices"
grep -q "warning: the runs are from different devices" "$dir/machines.err" || fail "no warning for two devices"
"$motorka" bench --compare "$dir/base" "$dir/nowhere" >/dev/null 2>"$dir/bad.err" && fail "--compare of a missing folder passed"
grep -q "no results.json" "$dir/bad.err" || fail "--compare of a missing folder: $(cat "$dir/bad.err")"

printf 'v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 1\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 1 4 3 2\n' >"$dir/pyramid.obj"
"$motorka" bench --mesh "$dir/pyramid.obj" --size 320x240 --shading gouraud --seconds 1 >"$dir/peer" \
  || fail "the peer workload failed"
grep -qE "ms per frame median" "$dir/peer" || fail "the peer workload does not print ms per frame"
# Four side faces and a quad base (two triangles) on five corners (the OBJ has no normals, so
# the smooth normals keep one vertex per corner).
grep -qE ", 6 triangles, 5 vertices," "$dir/peer" || fail "the peer workload does not print its triangle and vertex counts"
cat "$dir/peer"

# The scaling sweeps, quick: every point measured, the files written, and what they say is so:
# the object sweep holds its triangles near the total, the view draws a few of the grid's objects,
# and the scene of only those draws as many.
"$motorka" bench --scaling --quick --out "$dir/scaling" >"$dir/scaling.out" 2>"$dir/scaling.err" \
  || { cat "$dir/scaling.err"; fail "bench --scaling --quick failed"; }
for f in scaling.json scaling.md scaling_objects.png scaling_objects_memory.png scaling_triangles.png scaling_triangles_memory.png; do
  [ -s "$dir/scaling/$f" ] || fail "bench --scaling: $f is missing"
done
ls "$dir/scaling"/scaling_*.json >/dev/null 2>&1 && fail "bench --scaling left its scene files behind"
python3 - "$dir/scaling/scaling.json" <<'PY' || fail "bench --scaling: the points are not what they should be"
import json, sys
points = json.load(open(sys.argv[1]))["points"]
by = {}
for p in points:
    by.setdefault(p["sweep"], []).append(p)
    assert p["load_ms"] > 0 and p["first_frame_ms"] > 0 and p["frame_ms"] > 0, p
objects = [p for p in by["objects"] if not p["label"].startswith("merged")]
assert [p["objects"] for p in objects] == [2, 11, 101, 1001], [p["objects"] for p in objects]
assert all(15000 <= p["triangles"] <= 25000 for p in by["objects"]), [p["triangles"] for p in by["objects"]]
merged = [p for p in by["objects"] if p["label"].startswith("merged")][0]
assert merged["objects"] == 2 and merged["triangles"] == objects[-1]["triangles"], merged
assert [p["triangles"] // 1000 for p in by["triangles"]] == [10, 100], by["triangles"]
corner, only = by["view"]
assert corner["objects"] == 1001 and 0 < corner["drawn"] < 100, corner
assert only["objects"] == only["drawn"] == corner["drawn"] and only["triangles"] == corner["triangles"], (corner, only)
PY
grep -q "| view | corner_of_1000 |" "$dir/scaling/scaling.md" || fail "bench --scaling: no table"
echo "bench: all checks passed"
