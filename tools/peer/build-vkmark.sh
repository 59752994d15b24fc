#!/usr/bin/env bash
# Builds the peer, vkmark (the Vulkan benchmark, LGPL-2.1), at commit 83a128d with the offscreen
# window system of offscreen-winsys.patch beside this script, so that its shading scene runs on
# lavapipe with no display: it renders into plain VkImages and waits on each frame's fence
# instead of presenting. Also writes vkmark's cat (data/models/cat.3ds) as cat.obj, as vkmark
# reads it (export_obj.cpp), for `motorka bench --mesh`. Builds outside the project, in
# $PEER_DIR (default /tmp/motorka-peer); installs the Debian packages it needs; idempotent.
# The source: $VKMARK_TARBALL, a .tar.gz of the vkmark tree at that commit (its top folder
# vkmark/), when given; else a clone of the public repository at that commit.
# Prints the path of the vkmark binary last.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dir=${PEER_DIR:-/tmp/motorka-peer}
commit=83a128d
if [ -x "$dir/build/src/vkmark" ] && [ -s "$dir/cat.obj" ]; then echo "$dir/build/src/vkmark"; exit 0; fi
pkgs=(meson ninja-build pkg-config g++ git libvulkan-dev libglm-dev libassimp-dev libxcb1-dev
      libxcb-icccm4-dev libwayland-dev wayland-protocols libdrm-dev libgbm-dev mesa-vulkan-drivers)
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  echo "build-vkmark: installing ${missing[*]}" >&2
  "${sudo[@]}" apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
mkdir -p "$dir"
rm -rf "$dir/src" "$dir/build"
if [ -n "${VKMARK_TARBALL:-}" ]; then
  tar -xzf "$VKMARK_TARBALL" -C "$dir"
  mv "$dir/vkmark" "$dir/src"
else
  git clone -q https://github.com/vkmark/vkmark.git "$dir/src"
  git -C "$dir/src" checkout -q "$commit"
fi
(cd "$dir/src" && patch -s -p1 <"$here/offscreen-winsys.patch")
meson setup "$dir/build" "$dir/src" --buildtype=release >"$dir/meson.log" 2>&1 || { tail -20 "$dir/meson.log"; exit 1; }
ninja -C "$dir/build" -j"$(nproc)" >"$dir/ninja.log" 2>&1 || { tail -20 "$dir/ninja.log"; exit 1; }
c++ -O2 -o "$dir/export_obj" "$here/export_obj.cpp" $(pkg-config --cflags --libs assimp)
"$dir/export_obj" "$dir/src/data/models/cat.3ds" "$dir/cat.obj"
echo "$dir/build/src/vkmark"
