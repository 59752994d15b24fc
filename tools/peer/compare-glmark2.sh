#!/usr/bin/env bash
# The second peer, interleaved: glmark2's shading scene (OpenGL 2.0 on the same llvmpipe; Debian's
# glmark2-x11, the same cat as vkmark's) rendered off-screen with glFinish after each frame (one
# frame in flight), against `motorka bench --mesh` on the same mesh, size and shading, alternating
# run by run. glmark2 needs an X server: it runs under xvfb-run. Prints one line per run and the
# median ratio motorka/glmark2 per mode (lower is better).
# usage: compare-glmark2.sh MOTORKA_BINARY [SIZE=800x600] [ROUNDS=3] [SECONDS=5]
# The cat comes from vkmark's data, exported by build-vkmark.sh.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
motorka=$(realpath "${1:?usage: compare-glmark2.sh MOTORKA_BINARY [SIZE] [ROUNDS] [SECONDS]}")
size=${2:-800x600}; rounds=${3:-3}; secs=${4:-5}
missing=()
command -v glmark2 >/dev/null || missing+=(glmark2-x11)
command -v xvfb-run >/dev/null || missing+=(xvfb xauth)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
vkmark=$("$here/build-vkmark.sh" | tail -1)
cat=$(dirname "$(dirname "$(dirname "$vkmark")")")/cat.obj
peer_ms() {  # glmark2's FrameTime: the mean over its run
  xvfb-run -a -s "-screen 0 1920x1080x24" glmark2 --off-screen --frame-end finish -s "$size" \
    -b "shading:shading=$1:model=cat:duration=$secs" 2>&1 | sed -nE 's/.*FrameTime: ([0-9.]+) ms.*/\1/p' | tail -1
}
. "$here/interleave.sh"
interleave glmark2 "$cat"
