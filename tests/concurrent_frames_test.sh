#!/usr/bin/env bash
# Eight `motorka render --frames` processes at once into one folder (on a 2-core machine, so they
# contend for the cores, the pipeline cache and the folder), with disjoint ranges and with
# overlapping ones: every process finishes, every frame equals the one a single process renders, no
# frame is partial and no temporary file is left.
# usage: concurrent_frames_test.sh MOTORKA
set -euo pipefail
motorka=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
frames=24
args=(render --scene luxo --tess 12 --size 96x72)
# One pipeline cache for all of them, as a user's runs share theirs.
export MOTORKA_PIPELINE_CACHE="$dir/pipelines.bin"

mkdir "$dir/single"
"$motorka" "${args[@]}" --frames "0:$frames" --out "$dir/single/f_%04d.png" >/dev/null 2>"$dir/single.err" \
  || { cat "$dir/single.err"; fail "the single process"; }

# run_eight NAME RANGE...: the eight ranges at once into $dir/NAME, then the checks.
run_eight() {
  local name=$1; shift
  local out="$dir/$name" pids=() ranges=("$@") range i=0
  mkdir "$out"
  for range in "$@"; do
    "$motorka" "${args[@]}" --frames "$range" --out "$out/f_%04d.png" >"$out.$i.out" 2>"$out.$i.err" &
    pids+=($!)
    i=$((i + 1))
  done
  i=0
  for pid in "${pids[@]}"; do
    wait "$pid" || { cat "$out.$i.err"; fail "$name: process $i (frames ${ranges[$i]}) failed"; }
    i=$((i + 1))
  done
  local f n=0
  for f in "$dir/single"/f_*.png; do
    cmp -s "$f" "$out/$(basename "$f")" || fail "$name: $(basename "$f") is missing or differs from the single process's"
    n=$((n + 1))
  done
  [ "$(find "$out" -name '.*' -type f | wc -l)" -eq 0 ] || fail "$name: temporary files left: $(find "$out" -name '.*')"
  [ "$(ls "$out" | wc -l)" -eq "$frames" ] || fail "$name: $(ls "$out" | wc -l) files, not $frames"
  echo "$name: 8 processes ($*): all $n frames equal the single process's"
}

run_eight disjoint 0:3 3:6 6:9 9:12 12:15 15:18 18:21 21:24
# Every frame is rendered by two to four processes at once, each writing it in full.
run_eight overlapping 0:9 2:11 5:14 8:17 10:19 13:22 15:24 0:24
[ -s "$MOTORKA_PIPELINE_CACHE" ] || fail "the shared pipeline cache was not written"
