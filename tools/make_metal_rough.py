#!/usr/bin/env python3
"""Writes scenes/metal_rough.gltf: a 5 x 5 grid of spheres whose glTF materials run from
dielectric (left) to metal (right) and from smooth (top) to rough (bottom), one gold base colour,
a directional light and a camera: the picture of docs/scenes.md's metallic-roughness mapping.
Usage: tools/make_metal_rough.py OUT.gltf"""
import base64
import json
import math
import struct
import sys

COLUMNS = ROWS = 5
AROUND, ALONG = 48, 24  # sphere segments


def sphere():
    positions, indices = [], []
    for j in range(ALONG + 1):
        theta = math.pi * j / ALONG
        for i in range(AROUND + 1):
            phi = 2 * math.pi * i / AROUND
            positions.append((math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi)))
    for j in range(ALONG):
        for i in range(AROUND):
            a, b = j * (AROUND + 1) + i, (j + 1) * (AROUND + 1) + i
            indices += [a, b, a + 1, a + 1, b, b + 1]
    return positions, indices


def main(out):
    positions, indices = sphere()
    blob = b"".join(struct.pack("<3f", *p) for p in positions)  # unit sphere: the normals are the positions
    index_offset = len(blob)
    blob += b"".join(struct.pack("<H", k) for k in indices)
    lo = [min(p[c] for p in positions) for c in range(3)]
    hi = [max(p[c] for p in positions) for c in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "motorka tools/make_metal_rough.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 1.0}]}},
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": index_offset},
                        {"buffer": 0, "byteOffset": index_offset, "byteLength": len(blob) - index_offset}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": len(positions), "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5123, "type": "SCALAR", "count": len(indices)}],
        "materials": [], "meshes": [], "nodes": [],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 1.0, "zfar": 100.0}}],
    }
    for row in range(ROWS):
        for column in range(COLUMNS):
            k = len(gltf["materials"])
            gltf["materials"].append({"name": f"metallic {column / (COLUMNS - 1):g} roughness {max(0.05, row / (ROWS - 1)):g}",
                                      "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.766, 0.336, 1.0],
                                                               "metallicFactor": column / (COLUMNS - 1),
                                                               "roughnessFactor": max(0.05, row / (ROWS - 1))}})
            gltf["meshes"].append({"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 0}, "indices": 1, "material": k}]})
            gltf["nodes"].append({"mesh": k, "scale": [0.45] * 3,
                                  "translation": [column - (COLUMNS - 1) / 2, (ROWS - 1) / 2 - row, 0]})
    spheres = list(range(len(gltf["nodes"])))
    gltf["nodes"].append({"name": "camera", "camera": 0, "translation": [0, 0, 9.5]})
    # The light shines down its node's -z: turned toward (-1, -1.2, -1), from the upper right front.
    q = [-0.3687607, 0.3073006, 0.0, 0.8772582]
    gltf["nodes"].append({"name": "light", "rotation": q, "extensions": {"KHR_lights_punctual": {"light": 0}}})
    gltf["scenes"] = [{"nodes": spheres + [len(spheres), len(spheres) + 1]}]
    gltf["scene"] = 0
    with open(out, "w") as f:
        json.dump(gltf, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
