#!/usr/bin/env bash
# Runs spread over machines, here over local cores with GNU parallel as docs/many-machines.md's recipe does:
# a sequence in three shards is every frame once and the same frames as one run; a sweep in three
# shards, merged, has exactly the unsharded run's configurations in its order, plots included;
# and merging what is not one plan's shards, each once, is one line and a non-zero exit.
set -u
motorka=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export XDG_CACHE_HOME="$dir/cache"
fail() { echo "FAIL: $*"; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel is not installed (tools/setup.sh installs it)"

# A sequence: 0:17 in three shards into one folder (17 frames: blocks of 5, 6 and 6).
mkdir -p "$dir/shards" "$dir/whole"
render() { "$motorka" render --scene luxo --tess 6 --size 48x36 --frames 3:20 "$@"; }
parallel --halt now,fail=1 --jobs 3 "$motorka" render --scene luxo --tess 6 --size 48x36 --frames 3:20 --shard {}/3 \
  --out "$dir/shards/f_%03d.png" ::: 1 2 3 >"$dir/parallel.out" 2>"$dir/parallel.err" ||
  { cat "$dir/parallel.err"; fail "three render shards through parallel"; }
render --out "$dir/whole/f_%03d.png" >/dev/null 2>&1 || fail "the unsharded sequence"
[ "$(ls "$dir/shards" | wc -l)" -eq 17 ] || { ls "$dir/shards"; fail "the shards did not write 17 frames"; }
for f in $(seq 3 19); do
  name=$(printf 'f_%03d.png' "$f")
  cmp -s "$dir/shards/$name" "$dir/whole/$name" || fail "frame $f differs from the unsharded run (or is missing)"
done
# None twice: the shards' own counts add up to the range.
total=$(awk '/^wrote [0-9]+ frames/ { n += $2 } END { print n }' "$dir/parallel.out")
[ "$total" = 17 ] || { cat "$dir/parallel.out"; fail "the shards rendered $total frames, not 17"; }
"$motorka" render --scene slice --size 8x8 --frames 0:2 --shard 1/3 --out "$dir/x_%d.png" 2>"$dir/err" || fail "an empty shard fails"
grep -q "has no frames" "$dir/err" || fail "an empty shard does not say so"
"$motorka" render --scene slice --shard 1/2 --out "$dir/x.png" 2>"$dir/err" && fail "--shard without --frames: exit 0"
grep -q "give --frames" "$dir/err" || { cat "$dir/err"; fail "--shard without --frames: unclear error"; }
for bad in 0/3 4/3 3 a/b 1/0; do
  "$motorka" render --frames 0:4 --shard "$bad" --out "$dir/x_%d.png" 2>"$dir/err" && fail "--shard $bad: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "shard '$bad'" "$dir/err" || { cat "$dir/err"; fail "--shard $bad: not one line"; }
done

# A sweep: three shards through parallel, merged, against one run.
# A user's glTF beside the sphere: 12 configurations of the sphere, 3 of the glTF at its own geometry.
table=$(cd "$(dirname "$0")/../scenes" && pwd)/table.gltf
sweep=(bench --quick --scenes "sphere,$table" --tessellations 4,8,16 --frames 2)
"$motorka" "${sweep[@]}" --out "$dir/bench_whole" >/dev/null 2>&1 || fail "the unsharded sweep"
parallel --halt now,fail=1 --jobs 3 "$motorka" "${sweep[@]}" --shard {}/3 --out "$dir/bench_{}" ::: 1 2 3 \
  >/dev/null 2>"$dir/parallel.err" || { cat "$dir/parallel.err"; fail "three bench shards through parallel"; }
[ -s "$dir/bench_1/engine_costs.json" ] && [ ! -e "$dir/bench_2/engine_costs.json" ] || fail "engine costs: shard 1 measures them, only"
"$motorka" bench --merge "$dir/bench_3" "$dir/bench_1" "$dir/bench_2" --out "$dir/merged" >"$dir/out" || fail "bench --merge"
for f in results.csv results.json results.md engine_costs.json pareto_sphere.png pareto_table.png shard.json; do
  [ -s "$dir/merged/$f" ] || fail "the merged report lacks $f"
done
configs() { cut -d, -f1-6,24 "$1/results.csv"; }  # scene .. lamp, target_error
[ "$(configs "$dir/merged")" = "$(configs "$dir/bench_whole")" ] ||
  { diff <(configs "$dir/merged") <(configs "$dir/bench_whole"); fail "the merged configurations are not the unsharded run's"; }
rows=$(($(wc -l <"$dir/merged/results.csv") - 1))
shards=$(( $(wc -l <"$dir/bench_1/results.csv") + $(wc -l <"$dir/bench_2/results.csv") + $(wc -l <"$dir/bench_3/results.csv") - 3 ))
[ "$rows" -eq "$shards" ] || fail "the merge has $rows rows, the shards $shards"
cmp -s "$dir/merged/pareto_sphere.png" "$dir/bench_1/pareto_sphere.png" && fail "the merged plot is shard 1's, not redrawn"
grep -q "$rows configurations" "$dir/out" || fail "bench --merge does not say how many configurations"

merge_error() {  # merge_error WHAT PATTERN FOLDERS...
  local what=$1 pattern=$2
  shift 2
  "$motorka" bench --merge "$@" --out "$dir/bad" 2>"$dir/err" && fail "$what: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "$pattern" "$dir/err" || { cat "$dir/err"; fail "$what: not one line saying '$pattern'"; }
}
merge_error "a missing shard" "shard 2 of 3 is missing" "$dir/bench_1" "$dir/bench_3"
merge_error "a shard twice" "are both shard 1 of 3" "$dir/bench_1" "$dir/bench_1" "$dir/bench_2" "$dir/bench_3"
"$motorka" bench --quick --scenes sphere --tessellations 4 --frames 2 --shard 2/3 --out "$dir/other" >/dev/null 2>&1 || fail "another plan"
merge_error "another plan" "ran another plan" "$dir/bench_1" "$dir/other" "$dir/bench_3"
merge_error "not a bench folder" "no shard.json" "$dir/bench_1" "$dir/shards"
echo "shard: all checks passed"
