#!/usr/bin/env python3
"""Writes the hostile corpus: small files that claim too much, nest too deep or name what they may not.

usage: make_hostile_corpus.py DIR

Each case is a folder DIR/NAME holding the files and case.json: {"scene": FILE, "args": [...],
"expect": REGEX} (an empty scene: args are a whole command other than render). motorka runs with the case's folder as its working directory, so '..' and
absolute paths leave both the folder of the file that names them and the working directory.
DIR itself holds what the cases reach for outside their folders (outside.png, .obj, .gltf, ...).
The generator is deterministic; tests/hostile_files_test.py runs every case under limits.
"""
import base64
import json
import os
import struct
import sys
import zlib

DEPTH = 200_000  # far past any bound, in a file of a few hundred KB


def png(width, height, rows=None):
    """A PNG of the given size: grey pixels, or the header alone when rows is False (a lie)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
    if rows is False:
        body = chunk(b"IDAT", zlib.compress(b"\0" * 16))
    else:
        compressor = zlib.compressobj(9)
        row = b"\0" + b"\x80" * width
        data = b"".join(compressor.compress(row) for _ in range(height)) + compressor.flush()
        body = chunk(b"IDAT", data)
    return b"\x89PNG\r\n\x1a\n" + header + body + chunk(b"IEND", b"")


def data_uri(data, mime="application/octet-stream"):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode()


def gltf(extra=None, **parts):
    """A one-triangle glTF (embedded buffer) with `parts` replacing or adding top-level keys."""
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
         "buffers": [{"byteLength": len(positions), "uri": data_uri(positions)}],
         "bufferViews": [{"buffer": 0, "byteLength": len(positions)}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0]}]}
    g.update(parts)
    text = json.dumps(g)
    if extra:  # raw JSON text spliced in as "extras" (too deep for json.dumps)
        text = text[:-1] + ', "extras": ' + extra + "}"
    return text


def glb(json_text, binary=b""):
    j = json_text.encode()
    j += b" " * (-len(j) % 4)
    chunks = struct.pack("<I", len(j)) + b"JSON" + j
    if binary:
        binary += b"\0" * (-len(binary) % 4)
        chunks += struct.pack("<I", len(binary)) + b"BIN\0" + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def sphere(**more):
    o = {"geometry": {"surface": "sphere", "n": 8, "m": 8}}
    o.update(more)
    return o


def scene(objects):
    return json.dumps({"objects": objects})


DEEP_ARRAYS = "[" * DEPTH + "]" * DEPTH
DEEP_OBJECTS = '{"a":' * DEPTH + "1" + "}" * DEPTH
DEEP_LIMIT = r"nested deeper than 128 levels"
OUTSIDE = r"is outside the folders motorka may read"


def nested_children(levels):
    opening = '{"geometry": {"surface": "sphere", "n": 2, "m": 2}, "children": ['
    leaf = '{"geometry": {"surface": "sphere", "n": 2, "m": 2}}'
    return '{"objects": [' + opening * levels + leaf + "]}" * levels + "]}"


def node_chain(count):
    nodes = [{"children": [i + 1]} for i in range(count - 1)] + [{"mesh": 0}]
    return gltf(nodes=nodes)


def cases(root):
    """(name, {file: bytes or str or a callable(path)}, scene file, extra args, expected regex)"""
    fifo = lambda path: os.mkfifo(path)
    link = lambda target: (lambda path: os.symlink(target, path))
    folder = lambda path: os.mkdir(path)
    yield "scene_deep_arrays", {"s.json": '{"objects": ' + DEEP_ARRAYS + "}"}, "s.json", [], DEEP_LIMIT
    yield "scene_deep_objects", {"s.json": '{"objects": [], "camera": ' + DEEP_OBJECTS + "}"}, "s.json", [], DEEP_LIMIT
    yield "scene_deep_strings_then_arrays", {"s.json": '{"objects": [], "x": "' + "[{" * 1000 + '", "y": ' + DEEP_ARRAYS + "}"}, "s.json", [], DEEP_LIMIT
    yield "scene_deep_children", {"s.json": nested_children(100_000)}, "s.json", [], DEEP_LIMIT
    yield "scene_children_past_json_bound", {"s.json": nested_children(70)}, "s.json", [], DEEP_LIMIT
    yield "scene_long_key", {"s.json": '{"objects": [], "' + "k" * 1_000_000 + '": 1}'}, "s.json", [], r"^s\.json:1:17: k+ \(\.\.\.\) k+' \(expected one of: \$schema"
    yield "scene_long_mount", {"s.json": json.dumps({"objects": [sphere(name="o%d" % i) for i in range(2000)],
                                                     "lights": [{"position": [0, 1, 0, 1], "mount": "m" * 300_000}]})}, "s.json", [], r"lights\[0\]\.mount"
    yield "scene_long_path", {"s.json": scene([sphere(texture={"image": "a" * 1_000_000 + ".png"})])}, "s.json", [], r"objects\[0\]\.texture\.image: no such file"
    yield "scene_long_number", {"s.json": '{"tessellation": ' + "9" * 1_000_000 + ', "objects": []}'}, "s.json", [], r"tessellation"
    yield "scene_50_spheres_4096", {"s.json": scene([{"geometry": {"surface": "sphere", "n": 4096, "m": 4096},
                                                      "transform": {"translation": [i, 0, 0]}} for i in range(50)])}, \
        "s.json", ["--max-memory", "1G"], r"objects\[1\]: this object draws 33,554,432 triangles, 67,108,864 with the scene's others: over --max-triangles 64,000,000"
    yield "scene_distinct_spheres_memory", {"s.json": scene([{"geometry": {"surface": "sphere", "n": 2048, "m": 2047 - i}} for i in range(8)])}, \
        "s.json", ["--max-triangles", "0"], r"objects\[[0-9]\]: the mesh of this object \([0-9]+ vertices\) needs [0-9.]+ MiB.*over --max-memory 256\.0 MiB"
    # The error budget's key: nested deep, a number a megabyte long, and a budget that does not
    # lift the load-time claims (its ladder stays under --max-triangles too).
    yield "scene_budget_deep", {"s.json": '{"objects": [], "budget": ' + DEEP_OBJECTS + "}"}, "s.json", [], DEEP_LIMIT
    yield "scene_budget_long_number", {"s.json": '{"budget": {"maxFlip": ' + "9" * 1_000_000 + '}, "objects": []}'}, "s.json", [], r"budget\.maxFlip"
    yield "scene_budget_50_spheres_4096", {"s.json": json.dumps({"budget": {"maxFlip": 0.003}, "objects": [
        {"geometry": {"surface": "sphere", "n": 4096, "m": 4096}, "transform": {"translation": [i, 0, 0]}} for i in range(50)]})}, \
        "s.json", ["--max-memory", "1G"], r"objects\[1\]: this object draws 33,554,432 triangles, 67,108,864 with the scene's others: over --max-triangles 64,000,000"
    yield "scene_texture_dotdot", {"s.json": scene([sphere(texture={"image": "../outside.png"})])}, "s.json", [], r"texture\.image: '\.\./outside\.png' " + OUTSIDE
    yield "scene_texture_absolute", {"s.json": scene([sphere(texture={"image": os.path.join(root, "outside.png")})])}, "s.json", [], OUTSIDE
    yield "scene_texture_link", {"s.json": scene([sphere(texture={"image": "link.png"})]), "link.png": link("../outside.png")}, \
        "s.json", [], r"'link\.png' " + OUTSIDE + r" \(it leads to .*outside\.png"
    yield "scene_texture_link_to_device", {"s.json": scene([sphere(texture={"image": "zero.png"})]), "zero.png": link("/dev/zero")}, \
        "s.json", [], OUTSIDE + r" \(it leads to /dev/zero"
    yield "scene_texture_fifo", {"s.json": scene([sphere(texture={"image": "fifo.png"})]), "fifo.png": fifo}, "s.json", [], r"'fifo\.png' is a FIFO, not a file"
    if os.geteuid() == 0:
        device = lambda path: os.mknod(path, 0o600 | 0o020000, os.makedev(1, 5))
        yield "scene_texture_device", {"s.json": scene([sphere(texture={"image": "zero.png"})]), "zero.png": device}, "s.json", [], r"'zero\.png' is a character device, not a file"
    yield "scene_texture_folder", {"s.json": scene([sphere(texture={"image": "dir.png"})]), "dir.png": folder}, "s.json", [], r"'dir\.png' is a folder, not a file"
    yield "scene_texture_bomb", {"s.json": scene([sphere(texture={"image": "bomb.png"})]), "bomb.png": png(16384, 4096)}, \
        "s.json", [], r"texture\.image: cannot load the texture: the texture .*bomb\.png \(16384x4096\) needs 341\.3 MiB: over --max-memory 256\.0 MiB"
    yield "scene_texture_claims_past_limits", {"s.json": scene([sphere(texture={"image": "huge.png"})]), "huge.png": png(100000, 100000, rows=False)}, \
        "s.json", [], r"cannot read image huge\.png: (Invalid IHDR data|100000x100000 is larger than a texture may be)"
    yield "scene_mesh_dotdot", {"s.json": scene([{"geometry": {"surface": "mesh", "path": "../outside.obj"}}])}, "s.json", [], r"geometry\.path: '\.\./outside\.obj' " + OUTSIDE
    yield "scene_gltf_dotdot", {"s.json": scene([{"gltf": "../outside.gltf"}])}, "s.json", [], r"objects\[0\]\.gltf: '\.\./outside\.gltf' " + OUTSIDE
    yield "scene_includes_deep_gltf", {"s.json": scene([{"gltf": "deep.gltf"}]), "deep.gltf": gltf(extra=DEEP_ARRAYS)}, "s.json", [], r"objects\[0\]\.gltf: deep\.gltf: line 1, column [0-9]+: arrays and objects " + DEEP_LIMIT
    yield "gltf_deep_extras", {"m.gltf": gltf(extra=DEEP_ARRAYS)}, "m.gltf", [], DEEP_LIMIT
    yield "gltf_deep_extension_objects", {"m.gltf": gltf(extra=DEEP_OBJECTS)}, "m.gltf", [], DEEP_LIMIT
    yield "glb_deep_json_chunk", {"m.glb": glb(gltf(extra=DEEP_ARRAYS))}, "m.glb", [], r"its JSON chunk nests deeper than 128 levels"
    yield "gltf_node_chain", {"m.gltf": node_chain(20_000)}, "m.gltf", [], r"nodes nested deeper than 256"
    yield "gltf_unbacked_accessor", {"m.gltf": gltf(accessors=[{"componentType": 5126, "count": 16_000_000, "type": "VEC3"}])}, \
        "m.gltf", [], r"POSITION.*16000000 elements.*over --max-memory"
    yield "gltf_unbacked_accessor_past_bound", {"m.gltf": gltf(accessors=[{"componentType": 5126, "count": 2**31, "type": "VEC3"}])}, \
        "m.gltf", [], r"elements without a buffer view|over --max-memory"
    yield "gltf_buffer_claims_terabyte", {"m.gltf": gltf(buffers=[{"byteLength": 2**40, "uri": data_uri(b"\0" * 36)}])}, "m.gltf", [], r"m\.gltf: "
    yield "gltf_buffer_dotdot", {"m.gltf": gltf(buffers=[{"byteLength": 36, "uri": "../outside.bin"}])}, "m.gltf", [], r"'\.\./outside\.bin' " + OUTSIDE
    yield "gltf_buffer_percent_encoded", {"m.gltf": gltf(buffers=[{"byteLength": 36, "uri": "%2e%2e%2Foutside.bin"}])}, "m.gltf", [], r"'\.\./outside\.bin' " + OUTSIDE
    yield "gltf_buffer_absolute", {"m.gltf": gltf(buffers=[{"byteLength": 36, "uri": os.path.join(root, "outside.bin")}])}, "m.gltf", [], OUTSIDE
    yield "gltf_buffer_fifo", {"m.gltf": gltf(buffers=[{"byteLength": 36, "uri": "fifo.bin"}]), "fifo.bin": fifo}, "m.gltf", [], r"'fifo\.bin' is a FIFO, not a file"
    # Morph targets, weights channels and lines: each checked against the vertices it moves or joins.
    one = {"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"}
    yield "gltf_morph_target_short", {"m.gltf": gltf(
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}]}]}],
        accessors=[{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}, one])}, \
        "m.gltf", [], r"target 0 POSITION: 1 deltas for 3 vertices"
    yield "gltf_weights_without_targets", {"m.gltf": gltf(animations=[{"samplers": [{"input": 0, "output": 0}],
                                                                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}])}, \
        "m.gltf", [], r"animates the weights of a node whose mesh has no morph targets|input"
    # 20,000 targets naming one unbacked accessor of 3 million zeros: 340 KB claiming gigabytes.
    big = {"componentType": 5126, "count": 3_000_000, "type": "VEC3"}
    yield "gltf_morph_target_bomb", {"m.gltf": gltf(
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}] * 20_000}]}],
        accessors=[{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}, big])}, \
        "m.gltf", [], r"target 0 POSITION: 3000000 deltas for 3 vertices"
    yield "gltf_morph_targets_over_memory", {"m.gltf": gltf(
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 0}] * 20_000}]}],
        accessors=[dict(big, min=[0, 0, 0], max=[1, 1, 0])])}, \
        "m.gltf", [], r"target [0-9]+ POSITION .*over --max-memory 256\.0 MiB"
    yield "gltf_lines_odd", {"m.gltf": gltf(meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}])}, \
        "m.gltf", [], r"3 indices are not whole lines"
    textured = dict(materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}], textures=[{"source": 0}])
    yield "gltf_image_dotdot", {"m.gltf": gltf(images=[{"uri": "../outside.png"}], **textured)}, "m.gltf", [], r"'\.\./outside\.png' " + OUTSIDE
    yield "gltf_image_bomb", {"m.gltf": gltf(images=[{"uri": data_uri(png(16384, 4096), "image/png")}], **textured)}, \
        "m.gltf", [], r"image 0 \(16384x4096\) needs 341\.3 MiB: over --max-memory 256\.0 MiB"
    yield "gltf_meshopt_claims", {"m.gltf": gltf(extensionsUsed=["EXT_meshopt_compression"], bufferViews=[
        {"buffer": 0, "byteLength": 36, "extensions": {"EXT_meshopt_compression": {"buffer": 0, "byteLength": 36, "byteStride": 12,
                                                                                     "count": 2**30, "mode": "ATTRIBUTES"}}}])}, \
        "m.gltf", [], r"meshopt.*elements are more than its compressed bytes can hold"
    # check's suites name scenes and goldens as scene files name textures, and claim frames.
    check = lambda: ["check", "suite.json", "--out", "report", "--max-memory", "256M"]
    yield "suite_deep", {"suite.json": '{"cases": ' + DEEP_ARRAYS + "}"}, "", check(), DEEP_LIMIT
    yield "suite_scene_dotdot", {"suite.json": json.dumps({"cases": [{"name": "a", "scene": "../outside.gltf"}]})}, "", check(), \
        r"cases\[0\]\.scene: '\.\./outside\.gltf' " + OUTSIDE
    yield "suite_golden_dotdot", {"suite.json": json.dumps({"cases": [{"name": "a", "golden": "../outside.png"}]})}, "", check(), \
        r"cases\[0\]\.golden: '\.\./outside\.png' " + OUTSIDE
    yield "suite_golden_written_outside", {"suite.json": json.dumps({"cases": [{"name": "a", "golden": os.path.join(root, "new", "g.png")}]})}, \
        "", check(), r"cases\[0\]\.golden: '.*g\.png' is outside the folders motorka may write in"
    yield "suite_frame_claims_memory", {"suite.json": json.dumps({"cases": [{"name": "a", "size": "16384x16384"}]})}, "", check(), \
        r"cases\[0\]\.size: a case at 16384x16384 \(its frame, golden and FLIP\) needs 50\.0 GiB: over --max-memory 256\.0 MiB"
    yield "suite_long_name", {"suite.json": json.dumps({"cases": [{"name": "a" * 1_000_000}]})}, "", check(), r"cases\[0\]\.name: a case's name is 1 to 100"
    yield "suite_too_many_cases", {"suite.json": json.dumps({"cases": [{"name": "c%d" % i} for i in range(10001)]})}, "", check(), \
        r"10001 cases: a suite has at most 10000"
    # Shard folders given to check --merge: nested deep, and an image that leaves the folder.
    yield "check_merge_deep_shard", {"deep/shard.json": DEEP_ARRAYS}, "", ["check", "--merge", "deep", "--out", "out"], \
        r"deep/shard\.json:1:129: nested deeper than 128 levels"
    escaping = {"name": "a", "status": "passed", "message": "", "exceeded": [], "compared": False, "width": 1, "height": 1,
                "golden_width": 1, "golden_height": 1, "golden": "", "command": "", "drawn_with": "", "seconds": 0, "updated": "",
                "new_image": "images/../../outside.png", "golden_image": "", "flip_image": "",
                "thresholds": {"max_mean": 0, "max_p99": None, "max_pixels": None, "pixel_flip": 0.1}}
    yield "check_merge_image_outside", {
        "s/shard.json": json.dumps({"suite": "x", "suite_file": "x.json", "shard": 1, "of": 1, "plan": ["a"], "cases": [0]}),
        "s/results.json": json.dumps({"suite": "x", "suite_file": "x.json", "device": "d", "driver": "d", "lp_num_threads": "default",
                                      "command_line": "", "date": "", "seconds": 0, "cases": [escaping]})}, \
        "", ["check", "--merge", "s", "--out", "out"], r"s: an image outside images/: images/\.\./\.\./outside\.png"
    deep_report = {"deep/results.json": DEEP_ARRAYS, "deep/results.csv": ""}
    yield "bench_compare_deep_report", deep_report, "", ["bench", "--compare", "deep", "deep"], r"deep/results\.json:1:129: nested deeper than 128 levels"
    # A real Draco cube (the fuzz seed), its vertex and face counts turned to 2^32 - 1.
    seed = json.load(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fuzz", "corpus", "gltf", "draco.gltf")))
    stream = base64.b64decode(seed["buffers"][0]["uri"].split(",", 1)[1])
    for name, at in (("gltf_draco_claims_vertices", 12), ("gltf_draco_claims_faces", 13)):
        claims = stream[:at] + bytes([0xFF, 0xFF, 0xFF, 0xFF, 0x0F]) + stream[at + 1:]
        model = dict(seed, buffers=[{"byteLength": len(claims), "uri": data_uri(claims)}], bufferViews=[{"buffer": 0, "byteLength": len(claims)}])
        yield name, {"m.gltf": json.dumps(model)}, "m.gltf", [], r"mesh 0 primitive 0: the Draco data does not decode"
    yield "obj_index_past_vertices", {"m.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483647\n"}, "m.obj", [], r"m\.obj"
    yield "obj_mtllib_dotdot", {"m.obj": "mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n"}, "m.obj", [], r"mtllib '\.\./outside\.mtl' " + OUTSIDE
    yield "obj_mtllib_fifo", {"m.obj": "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "fifo.mtl": fifo}, "m.obj", [], r"mtllib 'fifo\.mtl' is a FIFO, not a file"
    yield "obj_map_dotdot", {"m.obj": "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n", "m.mtl": "newmtl a\nmap_Kd ../outside.png\n"}, \
        "m.obj", [], r"map_Kd: '\.\./outside\.png' " + OUTSIDE
    yield "scene_obj_mesh_map_dotdot", {"s.json": scene([{"geometry": {"surface": "mesh", "path": "m.obj"}}]),
                                        "m.obj": "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n", "m.mtl": "newmtl a\nmap_Kd ../outside.png\n"}, \
        "s.json", [], r"geometry\.path: cannot load the mesh: .*map_Kd: '\.\./outside\.png' " + OUTSIDE


def main():
    root = os.path.abspath(sys.argv[1])
    os.makedirs(root, exist_ok=True)
    # What the cases reach for outside their folders: real, valid files, so that only the rule refuses them.
    with open(os.path.join(root, "outside.png"), "wb") as f:
        f.write(png(4, 4))
    with open(os.path.join(root, "outside.obj"), "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with open(os.path.join(root, "outside.mtl"), "w") as f:
        f.write("newmtl a\nKd 1 0 0\n")
    with open(os.path.join(root, "outside.gltf"), "w") as f:
        f.write(gltf())
    with open(os.path.join(root, "outside.bin"), "wb") as f:
        f.write(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))
    names = []
    for name, files, scene_file, args, expect in cases(root):
        folder = os.path.join(root, name)
        os.makedirs(folder)
        for file, content in files.items():
            path = os.path.join(folder, file)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            if callable(content):
                content(path)
            else:
                with open(path, "wb") as f:
                    f.write(content.encode() if isinstance(content, str) else content)
        with open(os.path.join(folder, "case.json"), "w") as f:
            json.dump({"scene": scene_file, "args": args, "expect": expect}, f)
        names.append(name)
    print("\n".join(names))


if __name__ == "__main__":
    main()
