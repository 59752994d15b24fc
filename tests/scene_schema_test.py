#!/usr/bin/env python3
"""docs/scene.schema.json agrees with the loader: every scene in scenes/ and every example in
docs/scenes.md is valid, and files the loader refuses for their shape are refused by the schema."""
import json
import pathlib
import re
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "docs/scene.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

good = {str(p.relative_to(root)): p.read_text() for p in sorted((root / "scenes").glob("*.json"))}
doc = (root / "docs/scenes.md").read_text()
for i, block in enumerate(re.findall(r"```json\n(.*?)```", doc, re.S)):
    good[f"docs/scenes.md example {i + 1}"] = block
assert len(good) >= 7, good.keys()

bad = {
    "unknown key": '{"objects": [{"name": "a", "materal": {}}]}',
    "wrong type": '{"objects": [{"name": 7}]}',
    "axis of 2": '{"objects": [{"transform": {"axis": [1, 0]}}]}',
    "negative n": '{"objects": [{"geometry": {"surface": "sphere", "n": -4}}]}',
    "negative shininess": '{"materials": {"m": {"shininess": -1}}, "objects": []}',
    "alpha 1.5": '{"objects": [{"material": {"alpha": 1.5}}]}',
    "unknown surface": '{"objects": [{"geometry": {"surface": "spere"}}]}',
    "rim on a sphere": '{"objects": [{"geometry": {"surface": "sphere", "rim": 2}}]}',
    "nine lights": '{"lights": [' + ", ".join(['{"position": [0, 1, 0, 1]}'] * 9) + '], "objects": []}',
    "w = 2": '{"lights": [{"position": [0, 1, 0, 2]}], "objects": []}',
    "no objects": "{}",
    "keys with rate": '{"objects": [{"transform": {"angle": {"keys": [[0, 1]], "rate": 2}}}]}',
    "image and checkerboard": '{"objects": [{"texture": {"image": "a.png", "checkerboard": 4}}]}',
}

failures = []
for name, text in good.items():
    errors = list(validator.iter_errors(json.loads(text)))
    if errors:
        failures.append(f"{name}: valid for the loader, refused by the schema: {errors[0].message} at {list(errors[0].path)}")
for name, text in bad.items():
    if validator.is_valid(json.loads(text)):
        failures.append(f"bad file '{name}': refused by the loader, accepted by the schema")
for f in failures:
    print(f)
print(f"{len(good)} good files, {len(bad)} bad ones: {len(failures)} disagreements")
sys.exit(1 if failures else 0)
