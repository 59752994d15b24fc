#!/usr/bin/env bash
# The installed engine as a user meets it: `cmake --install` into a fresh prefix, no Vulkan in the
# public headers, examples/hello_scene built against it twice (find_package and pkg-config) and run
# with validation on. Its picture must equal `motorka render` of the same three-level hierarchy
# written as a scene file, at two arm angles (and the two angles must differ).
set -u
build=$1 motorka=$2 imgdiff=$3 source=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export MOTORKA_VALIDATION=1 MOTORKA_PIPELINE_CACHE=off

cmake --install "$build" --prefix "$dir/prefix" >"$dir/install.log" || { cat "$dir/install.log"; fail "cmake --install"; }
inc="$dir/prefix/include/motorka"
[ -f "$inc/motorka.hpp" ] && [ -f "$inc/render/offscreen_renderer.hpp" ] || fail "public headers missing"
! grep -rlE 'vulkan|Vk[A-Z]|VK_' "$inc" || fail "a public header exposes Vulkan (above)"
[ ! -e "$inc/gpu" ] || fail "the GPU backend's headers were installed"
ls "$dir"/prefix/lib*/cmake/motorka/motorkaConfig.cmake >/dev/null || fail "no CMake package"
[ -x "$dir/prefix/bin/motorka" ] || fail "the motorka executable was not installed"
[ -s "$dir/prefix/share/man/man1/motorka.1" ] || fail "the manual page was not installed"
# The Python package, where the build has it: installed under the prefix's dist-packages, and
# importable from there alone (not from the build tree).
if grep -q '^MOTORKA_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  python=$(sed -n 's/^MOTORKA_PYTHON_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
  site=$(ls -d "$dir"/prefix/lib/python3*/*-packages 2>/dev/null | head -1)
  [ -f "$site/motorka/__init__.py" ] || fail "the Python package was not installed (in $dir/prefix/lib)"
  (cd "$dir" && PYTHONPATH=$site "$python" -c "import motorka, sys; assert motorka.__file__.startswith('$site'); f = motorka.Renderer().render(motorka.Scene.builtin('slice'), size=(32, 24)); sys.exit(0 if f.shape == (24, 32, 4) else 1)") ||
    fail "the installed Python package does not render"
fi

# find_package(motorka), with nothing from the build tree.
cmake -S "$source/examples/hello_scene" -B "$dir/hello" -DCMAKE_PREFIX_PATH="$dir/prefix" >"$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; fail "configuring the example"; }
cmake --build "$dir/hello" >"$dir/build.log" 2>&1 || { cat "$dir/build.log"; fail "building the example"; }
# pkg-config motorka.
pc=$(ls -d "$dir"/prefix/lib*/pkgconfig | head -1)
flags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags --libs motorka) || fail "pkg-config motorka"
c++ -o "$dir/hello_pc" "$source/examples/hello_scene/hello_scene.cpp" $flags || fail "building with pkg-config's flags"

scene() {  # scene DEGREES: the example's hierarchy as a scene file
  cat <<JSON
{"camera": {"eye": [0, 2, 6], "lookat": [0, 1.2, 0], "fov": 45, "near": 0.1, "far": 100},
 "lights": [{"ambient": 0.3, "emission": 0.9, "position": [3, 5, 4, 1]}],
 "objects": [{"name": "base", "transform": {"translation": [0, 0.2, 0]}, "children": [
   {"name": "plate", "geometry": {"surface": "sphere", "n": 48, "m": 48},
    "material": {"ka": [0.04, 0.06, 0.14], "kd": [0.2, 0.3, 0.7], "ks": 0.4, "shininess": 40},
    "transform": {"scale": [1.5, 0.2, 1.5]}},
   {"name": "arm", "transform": {"translation": [0, 0.1, 0], "axis": [0, 0, 1], "angle": $1}, "children": [
     {"name": "rod", "geometry": {"surface": "sphere", "n": 48, "m": 48},
      "material": {"ka": [0.16, 0.14, 0.04], "kd": [0.8, 0.7, 0.2], "ks": 0.4, "shininess": 40},
      "transform": {"scale": [0.12, 1, 0.12], "translation": [0, 1, 0]}},
     {"name": "tip", "transform": {"translation": [0, 2, 0]}, "children": [
       {"name": "ball", "geometry": {"surface": "sphere", "n": 48, "m": 48},
        "material": {"ka": [0.16, 0.03, 0.02], "kd": [0.8, 0.15, 0.1], "ks": 0.4, "shininess": 40},
        "transform": {"scale": 0.35}}]}]}]}]}
JSON
}

for degrees in 30 -55; do
  "$dir/hello/hello_scene" "$dir/cmake_$degrees.png" "$degrees" >"$dir/out" 2>&1 || { cat "$dir/out"; fail "hello_scene $degrees"; }
  grep -q "640x480, 3 draws" "$dir/out" || { cat "$dir/out"; fail "hello_scene did not draw its 3 parts"; }
  "$dir/hello_pc" "$dir/pc_$degrees.png" "$degrees" >/dev/null || fail "the pkg-config build, $degrees"
  cmp -s "$dir/cmake_$degrees.png" "$dir/pc_$degrees.png" || fail "the two builds drew different pictures"
  scene "$degrees" >"$dir/hello_$degrees.json"
  "$motorka" render --scene "$dir/hello_$degrees.json" --size 640x480 --out "$dir/cli_$degrees.png" >/dev/null ||
    fail "motorka render of the same scene"
  "$imgdiff" --per-channel 1 --max-off 0.0005 "$dir/cmake_$degrees.png" "$dir/cli_$degrees.png" ||
    fail "hello_scene at $degrees degrees differs from motorka render of the same hierarchy"
done
! "$imgdiff" "$dir/cmake_30.png" "$dir/cmake_-55.png" >/dev/null 2>&1 || fail "the arm's angle changed nothing"
# The error budget through the installed API: the frame meets it, and says what each part got.
"$dir/hello/hello_scene" "$dir/budget.png" 30 0.004 >"$dir/out" 2>&1 || { cat "$dir/out"; fail "hello_scene with a budget"; }
measured=$(sed -nE 's/.*mean FLIP ([0-9.]+) measured, at most 0.004 asked/\1/p' "$dir/out")
[ -n "$measured" ] && awk -v m="$measured" 'BEGIN { exit !(m <= 0.004) }' || { cat "$dir/out"; fail "the budget's frame: '$measured'"; }
for part in plate rod ball; do grep -q "^$part: \(gouraud\|phong\)" "$dir/out" || { cat "$dir/out"; fail "no choice for $part"; }; done
echo "install test: passed"
