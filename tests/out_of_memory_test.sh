#!/usr/bin/env bash
# Memory exhaustion outside Vulkan: under a lowered address-space limit (ulimit -v) a tessellation,
# a texture, a glTF that claims more than memory holds and a large OBJ each end in one line that
# names what could not be made, never std::bad_alloc or a kill. Release build only: the sanitizers
# reserve terabytes of address space for their shadow memory, so no limit can be set under them.
# usage: out_of_memory_test.sh MOTORKA PYTHON3
set -euo pipefail
motorka=$1
python=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect_oom WHAT "LIMIT_KB..." PATTERN ARGS...: under each limit (in KiB) the run either succeeds or
# exits 1 with one line on stderr, never std::bad_alloc, a signal or a partial output; under at least
# one the line matches PATTERN (where exactly memory runs out differs a little from machine to machine).
expect_oom() {
  local what=$1 limits=$2 pattern=$3 limit matched=""; shift 3
  for limit in $limits; do
    local rc=0
    rm -f "$dir/out.png"
    (ulimit -v "$limit"; exec "$motorka" "$@" >"$dir/out" 2>"$dir/err") || rc=$?
    echo "$what (ulimit -v $limit): exit $rc: $(cat "$dir/err")"
    [ "$rc" -eq 0 ] && continue
    [ "$rc" -eq 1 ] || fail "$what: exit $rc, not 1"
    [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "$what: not one line on stderr"
    grep -qE '^(motorka: error: |[^ ]+\.json(:[0-9]+:[0-9]+)?: )' "$dir/err" || fail "$what: the line does not start with 'motorka: error: ' or the scene file"
    grep -q 'bad_alloc' "$dir/err" && fail "$what: says std::bad_alloc"
    [ -e "$dir/out.png" ] && fail "$what: wrote its output"
    grep -qE "$pattern" "$dir/err" && matched=$limit
  done
  [ -n "$matched" ] || fail "$what: no limit gave a line matching '$pattern'"
}

# A surface tessellated past memory: the line names the object and what to lower.
expect_oom "LuxoGrandpa at --tess 2048" "1000000 1200000" "out of memory building the mesh of '[a-z ]+' \([0-9]+ vertices, [0-9.]+ MiB\): lower its tessellation" \
  render --tess 2048 --size 64x48 --out "$dir/out.png"
# A texture whose pixels do not fit (8000x8000, a small file).
"$python" -c "from PIL import Image; Image.new('RGB', (8000, 8000), (200, 100, 50)).save('$dir/big.png')"
expect_oom "an 8000x8000 texture" "200000 250000 300000" "cannot read image .*big.png: out of memory for its pixels" \
  render --scene gallery --texture "$dir/big.png" --size 64x48 --out "$dir/out.png"
# A glTF whose buffer (229 MiB of zeros, a sparse file) and accessor of 20 million points claim more
# than the limit leaves.
"$python" - "$dir" <<'EOF'
import json, sys
n = 20000000
gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": [{"byteLength": n * 12, "uri": "claims.bin"}],
        "bufferViews": [{"buffer": 0, "byteLength": n * 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3",
                       "min": [0, 0, 0], "max": [0, 0, 0]}]}
json.dump(gltf, open(sys.argv[1] + "/claims.gltf", "w"))
EOF
truncate -s 240000000 "$dir/claims.bin"
expect_oom "a glTF of 20 million points" "250000 300000 350000" "claims.gltf: .*out of memory reading .*claims.bin" \
  render --scene "$dir/claims.gltf" --size 64x48 --out "$dir/out.png"
expect_oom "a glTF of 20 million points, its buffer read" "550000 600000 700000" "claims.gltf: out of memory: its buffers, images and meshes need more" \
  render --scene "$dir/claims.gltf" --size 64x48 --out "$dir/out.png"
# An OBJ of 1.5 million vertices (52 MiB): the reader runs out, or the mesh does.
awk 'BEGIN { srand(1); for (i = 0; i < 1500000; i++) printf "v %f %f %f\n", rand(), rand(), rand();
             for (i = 1; i < 1499998; i += 3) printf "f %d %d %d\n", i, i + 1, i + 2 }' >"$dir/big.obj"
expect_oom "a 52 MiB OBJ, read" "350000 400000" "cannot load mesh .*big.obj: out of memory for its [0-9]+ MiB of OBJ" \
  render --scene "$dir/big.obj" --size 64x48 --out "$dir/out.png"
expect_oom "a 52 MiB OBJ, its mesh" "500000 600000" "out of memory building the mesh of 'big' \(1499997 vertices" \
  render --scene "$dir/big.obj" --size 64x48 --out "$dir/out.png"
# A scene file of 200,000 objects (23 MiB) whose parse does not fit: the line names the file.
"$python" - "$dir" <<'EOF'
import json, sys
objects = [{"name": "o%d" % i, "geometry": {"surface": "sphere", "n": 2, "m": 2}, "transform": {"translation": [i % 100, i // 100, 0]}}
           for i in range(200000)]
json.dump({"objects": objects}, open(sys.argv[1] + "/many.json", "w"))
EOF
expect_oom "a 23 MiB scene file, parsed" "400000 600000" "many.json: out of memory parsing its [0-9]+ MiB of JSON" \
  render --scene "$dir/many.json" --size 64x48 --out "$dir/out.png"
echo "every allocation that failed was named in one line"
