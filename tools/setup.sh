#!/usr/bin/env bash
# Installs every Debian 12 package that motorka's build, tests and demo need.
# Idempotent and quiet: packages already installed are skipped; runs as root or through sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers
  glslang-tools spirv-tools
  libglm-dev libglfw3-dev libstb-dev libpng-dev zlib1g-dev libjpeg-dev libdeflate-dev libcli11-dev
  libtinyobjloader-dev libmeshoptimizer-dev nlohmann-json3-dev libtinygltf-dev libdraco-dev
  libimgui-dev  # the demo's overlay (its GLFW and Vulkan backends are built from the sources it ships)
  libembree-dev  # the reference renderer's ray tracing (Embree 3)
  libcairo2-dev fonts-dejavu-core  # the benchmark's plots (PNG and SVG) and their font
  libgtest-dev
  python3-jsonschema  # the scene schema's test
  python3-matplotlib  # its magma colour map, read at build time for the FLIP error maps
  chromium chromium-driver python3-selenium  # the benchmark's HTML report, tested in a real browser
  python3-scipy  # checks bench --compare's statistics against scipy's
  pybind11-dev python3-dev python3-numpy  # the Python module (-DMOTORKA_PYTHON=ON)
  python3-pytest python3-nbclient python3-ipykernel python3-pandas  # its tests, and the notebook run top to bottom
  parallel  # the sharding test runs shards through GNU parallel
  universal-ctags  # tools/code_size.sh counts function lengths with it (the house_rules test)
  help2man man-db  # the manual page, from the commands' --help; its test reads it with man
  clang libclang-rt-14-dev
  xvfb xauth openbox  # openbox: a window manager, so that the demo test can really minimize
  libxrandr2 libxinerama1 libxcursor1 libxi6 libx11-xcb1  # GLFW loads these at run time
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
echo "motorka setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq >/dev/null
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
