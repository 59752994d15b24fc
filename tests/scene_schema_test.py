#!/usr/bin/env python3
"""docs/scene.schema.json agrees with the loader: every scene in scenes/ and every example in
docs/scenes.md is valid, and files the loader refuses for their shape are refused by the schema.
docs/check.schema.json the same for check's suites: examples/frame_tests/suite.json and the suites
of docs/check.md are valid, suites that check refuses for their shape are refused."""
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

check_schema = json.loads((root / "docs/check.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(check_schema)
check_validator = jsonschema.Draft202012Validator(check_schema)
good_suites = {"examples/frame_tests/suite.json": (root / "examples/frame_tests/suite.json").read_text()}
check_doc = (root / "docs/check.md").read_text()
for i, block in enumerate(re.findall(r"```json\n(.*?)```", check_doc, re.S)):
    if '"cases"' in block:
        good_suites[f"docs/check.md suite {i + 1}"] = block
assert len(good_suites) >= 2, good_suites.keys()
bad_suites = {
    "no cases": '{"name": "x"}',
    "empty cases": '{"cases": []}',
    "unknown key": '{"cases": [{"name": "a", "tesselation": 8}]}',
    "nameless": '{"cases": [{"scene": "luxo"}]}',
    "a name that leaves its folder": '{"cases": [{"name": "../a"}]}',
    "threshold over 1": '{"defaults": {"maxMean": 2}, "cases": [{"name": "a"}]}',
    "golden in defaults": '{"defaults": {"golden": "g.png"}, "cases": [{"name": "a"}]}',
    "frames": '{"cases": [{"name": "a", "frames": "0:3"}]}',
    "budget and tess": '{"cases": [{"name": "a", "maxFlip": 0.01, "tess": 8}]}',
    "fractional maxPixels": '{"cases": [{"name": "a", "maxPixels": 2.5}]}',
}
for name, text in good_suites.items():
    errors = list(check_validator.iter_errors(json.loads(text)))
    if errors:
        failures.append(f"{name}: a suite check reads, refused by the schema: {errors[0].message} at {list(errors[0].path)}")
for name, text in bad_suites.items():
    if check_validator.is_valid(json.loads(text)):
        failures.append(f"bad suite '{name}': refused by check, accepted by the schema")
for f in failures:
    print(f)
print(f"{len(good)} good files, {len(bad)} bad ones, {len(good_suites)} good suites, {len(bad_suites)} bad ones: {len(failures)} disagreements")
sys.exit(1 if failures else 0)
