#!/usr/bin/env bash
# The peer comparison, interleaved: vkmark's shading scene (its cat, 14,348 triangles, drawn
# non-indexed, one frame in flight) against `motorka bench --mesh` on the same mesh, size and
# shading, alternating run by run, since a shared machine's speed drifts by tens of percent across
# minutes. Prints one line per run and the median ratio motorka/vkmark per mode (lower is better).
# vkmark's figure is the median of its offscreen frame log, less the first five frames.
# usage: compare.sh MOTORKA_BINARY [SIZE=800x600] [ROUNDS=3] [SECONDS=5]
# vkmark is built by build-vkmark.sh (VKMARK_TARBALL and PEER_DIR are passed on to it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
motorka=$(realpath "${1:?usage: compare.sh MOTORKA_BINARY [SIZE] [ROUNDS] [SECONDS]}")
size=${2:-800x600}; rounds=${3:-3}; secs=${4:-5}
vkmark=$("$here/build-vkmark.sh" | tail -1)
dir=$(dirname "$(dirname "$(dirname "$vkmark")")")
export VKMARK_WINDOW_SYSTEM_DIR="$dir/build/src" VKMARK_DATA_DIR="$dir/src/data" XDG_RUNTIME_DIR="$dir/xdg"
mkdir -p -m 700 "$XDG_RUNTIME_DIR"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
peer_ms() {  # vkmark's frame log, less its first five frames: the median
  "$vkmark" --winsys offscreen -s "$size" -p immediate -b "shading:shading=$1:duration=$secs" \
    --winsys-options "offscreen-sync=present:offscreen-frame-log=$log" >/dev/null 2>&1
  python3 -c "import statistics, sys; x = [float(l.split()[-1]) for l in open(sys.argv[1]) if l.strip() and not l.startswith('#')][5:]; print(f'{statistics.median(x):.3f}')" "$log"
}
. "$here/interleave.sh"
interleave vkmark "$dir/cat.obj"
