# Sourced by compare.sh and compare-glmark2.sh: ROUNDS rounds of the peer against
# `motorka bench --mesh`, alternating run by run (a shared machine's speed drifts by tens of percent
# across minutes), one line per run and the median ratio motorka/peer per mode (lower is better).
# The caller defines peer_ms SHADING (the peer's ms per frame) and sets motorka, size, secs, rounds.

# motorka's figure: the number before 'ms per frame median' in `bench --mesh`'s output line.
motorka_ms() {  # motorka_ms MESH SHADING
  "$motorka" bench --mesh "$1" --size "$size" --shading "$2" --seconds "$secs" 2>/dev/null |
    grep -oE '[0-9.]+ ms per frame median' | grep -oE '^[0-9.]+'
}

interleave() {  # interleave PEER_NAME MESH
  local name=$1 mesh=$2 runs r s p m
  runs=$(mktemp)
  for r in $(seq "$rounds"); do
    for s in gouraud phong; do
      p=$(peer_ms "$s")
      [ -n "$p" ] || { echo "$name gave no frame time" >&2; rm -f "$runs"; return 1; }
      m=$(motorka_ms "$mesh" "$s")
      echo "round $r $s: $name $p ms, motorka $m ms, ratio $(python3 -c "print(f'{$m / $p:.2f}')")"
    done
  done | tee "$runs"
  for s in gouraud phong; do
    grep " $s:" "$runs" | awk '{print $NF}' | sort -n | awk -v s="$s" '{a[NR] = $1} END {print "median ratio " s ": " a[int((NR + 1) / 2)]}'
  done
  rm -f "$runs"
}
