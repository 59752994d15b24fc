#!/usr/bin/env python3
"""`motorka compare` and `motorka check` as a CI user meets them, on a copy of examples/frame_tests:

- compare: the same image (FLIP 0, exit 0), another (its figures, exit 1 over a threshold, its
  map), sizes that differ (one line, exit 1), --json;
- check: the suite passes with every FLIP exactly 0 (its goldens were drawn by this renderer), also
  with LP_NUM_THREADS=1; one case changed (its tessellation) fails in exactly that case, and a
  material changed in a scene file fails exactly the cases that draw it, each figure equal to
  `compare`'s on the same images; --update writes those goldens and nothing else, then the suite
  passes; --update=all; a missing golden (the new frame beside it); a size mismatch; junit.xml
  parsed and counted; shards merged equal one run; bad suites refused in one line each.

The validation layer is on: any message fails the run (exit 3).

  check_test.py MOTORKA SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

motorka, source = sys.argv[1], Path(sys.argv[2])
work = Path(tempfile.mkdtemp(prefix="motorka_check_"))
env = dict(os.environ, MOTORKA_VALIDATION="1", XDG_CACHE_HOME=str(work / "cache"))
failures = []


def run(*args, extra_env=None):
    return subprocess.run([motorka, *map(str, args)], capture_output=True, text=True, env=dict(env, **(extra_env or {})), timeout=600)


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"))
    if not ok:
        failures.append(what)


def fresh_suite(name):
    """A copy of the example suite (its scenes and goldens) to change."""
    d = work / name
    shutil.copytree(source / "examples" / "frame_tests", d)
    return d


def results(out):
    return json.loads((out / "results.json").read_text())


def junit(out):
    root = ET.parse(out / "junit.xml").getroot()
    suite = root.find("testsuite")
    cases = {c.get("name"): c for c in suite.findall("testcase")}
    return root, suite, cases


def edit_case(suite_dir, name, **changes):
    path = suite_dir / "suite.json"
    suite = json.loads(path.read_text())
    for case in suite["cases"]:
        if case["name"] == name:
            case.update(changes)
    path.write_text(json.dumps(suite, indent=2))


def status_of(out):
    return {c["name"]: c["status"] for c in results(out)["cases"]}


# --- compare
base = source / "examples" / "frame_tests" / "goldens"
golden = base / "luxo-phong.png"
r = run("compare", golden, golden)
check("compare: an image with itself", r.returncode == 0 and "mean 0, p95 0, p99 0, max 0, 0 pixels" in r.stdout, r.stdout + r.stderr)
coarse = work / "coarse.png"
r = run("render", "--scene", "luxo", "--size", "320x240", "--shading", "phong", "--tess", "10", "--time", "2.5", "-o", coarse)
check("render a coarser frame", r.returncode == 0, r.stderr)
r = run("compare", golden, coarse, "--json")
figures = json.loads(r.stdout) if r.returncode == 0 else {}
check("compare --json without thresholds passes", r.returncode == 0 and figures.get("passed") is True, r.stdout + r.stderr)
check("compare: the figures are ordered", 0 < figures.get("mean", 0) and figures.get("p95", 1) <= figures.get("p99", 0) <= figures.get("max", 0) <= 1,
      str(figures))
check("compare: the pixels over 0.1 are counted", 0 < figures.get("pixels_over", 0) < figures.get("pixels", 0) == 320 * 240, str(figures))
mean = figures.get("mean", 0)
r = run("compare", golden, coarse, "--max-mean", mean * 0.99, "--map", work / "map.png")
check("compare: over --max-mean exits 1", r.returncode == 1 and "over the threshold: mean FLIP" in r.stderr, r.stdout + r.stderr)
check("compare: --map is a PNG", (work / "map.png").read_bytes()[:4] == b"\x89PNG")
r = run("compare", golden, coarse, "--max-mean", mean * 1.01, "--max-p99", 1, "--max-pixels", figures.get("pixels_over", 0))
check("compare: within every threshold exits 0", r.returncode == 0, r.stdout + r.stderr)
r = run("compare", golden, coarse, "--max-pixels", figures.get("pixels_over", 1) - 1)
check("compare: over --max-pixels exits 1", r.returncode == 1 and "pixels over FLIP 0.1 >" in r.stderr, r.stderr)
small = work / "small.png"
run("render", "--scene", "luxo", "--size", "160x120", "-o", small)
r = run("compare", golden, small)
lines = r.stderr.strip().splitlines()
check("compare: sizes that differ are one line", r.returncode == 1 and len(lines) == 1 and "320x240" in lines[0] and "160x120" in lines[0],
      r.stderr)

# --- check: the suite as committed passes, every FLIP exactly 0, at any thread count
suite = fresh_suite("passing")
for label, extra in (("", None), (" with LP_NUM_THREADS=1", {"LP_NUM_THREADS": "1"})):
    out = work / ("pass_out" + ("1" if extra else ""))
    r = run("check", suite / "suite.json", "--out", out, extra_env=extra)
    check("check: the example suite passes" + label, r.returncode == 0 and "5 of 5 cases passed" in r.stdout, r.stdout + r.stderr[-2000:])
    if r.returncode == 0:
        means = [c["flip"]["mean"] for c in results(out)["cases"]]
        maxima = [c["flip"]["max"] for c in results(out)["cases"]]
        check("check: each case equals its golden exactly" + label, means == [0.0] * 5 and maxima == [0.0] * 5, str(means))
root, js, cases = junit(work / "pass_out")
check("junit.xml: 5 tests, no failures", (js.get("tests"), js.get("failures"), js.get("errors")) == ("5", "0", "0") and len(cases) == 5,
      str(js.attrib))
check("check: its report names the device", "llvmpipe" in results(work / "pass_out")["device"] or "lavapipe" in results(work / "pass_out")["driver"],
      results(work / "pass_out")["device"])

# --- one case's tessellation changed: exactly that case fails
suite = fresh_suite("tess")
edit_case(suite, "luxo-phong", tess=12)
out = work / "tess_out"
r = run("check", suite / "suite.json", "--out", out)
fails = [l for l in r.stderr.splitlines() if "check: FAIL" in l or "check: ERROR" in l]
check("check: a changed tessellation fails", r.returncode == 1 and len(fails) == 1 and "luxo-phong" in fails[0] and "mean FLIP" in fails[0],
      r.stderr[-2000:])
check("check: only that case", status_of(out) == {"luxo-phong": "failed", "luxo-gouraud-planar": "passed", "gallery-npr": "passed",
                                                   "shelf": "passed", "shelf-budget": "passed"}, str(status_of(out)))
case = next(c for c in results(out)["cases"] if c["name"] == "luxo-phong")
r2 = run("compare", suite / "goldens" / "luxo-phong.png", out / case["new_image"], "--json")
same = json.loads(r2.stdout) if r2.returncode == 0 else {}
check("check's figures are compare's", all(abs(same.get(k, -1) - case["flip"][k]) < 1e-12 for k in ("mean", "p95", "p99", "max"))
      and same.get("pixels_over") == case["flip"]["pixels_over"], f"{same} vs {case['flip']}")
check("check: the case's command is render's, with the tessellation", "--tess 12" in case["command"] and case["command"].startswith("motorka render --scene luxo"),
      case["command"])
redo = run(*case["command"].split()[1:-2], "--out", work / "redo.png")
r2 = run("compare", out / case["new_image"], work / "redo.png", "--max-mean", 0)
check("the case's command draws the same frame", redo.returncode == 0 and r2.returncode == 0 and "mean 0," in r2.stdout, redo.stderr + r2.stdout)
root, js, cases = junit(out)
failure = cases["luxo-phong"].find("failure")
check("junit.xml: one failure, on that case, with its figures",
      js.get("failures") == "1" and failure is not None and "mean FLIP" in failure.get("message", "") and
      all(cases[n].find("failure") is None for n in cases if n != "luxo-phong"), ET.tostring(root, encoding="unicode")[:1500])
for name in ("new_image", "golden_image", "flip_image"):
    check(f"check: the failing case's {name} is written", (out / case[name]).is_file(), case[name])

# --- a material changed in a scene file: the two cases that draw it fail
scene = suite / "scenes" / "shelf.json"
scene.write_text(scene.read_text().replace('"kd": [0.45, 0.35, 0.12]', '"kd": [0.25, 0.35, 0.5]'))
edit_case(suite, "luxo-phong", tess=32)
r = run("check", suite / "suite.json", "--out", out)
check("check: a changed material fails the cases that draw it",
      r.returncode == 1 and {k for k, v in status_of(out).items() if v != "passed"} == {"shelf", "shelf-budget"}, str(status_of(out)))

# --- --update writes the failing cases' goldens, and nothing else; then the suite passes
before = {p.name: p.read_bytes() for p in (suite / "goldens").glob("*.png")}
r = run("check", suite / "suite.json", "--out", out, "--update")
updated = re.findall(r"^updated (\S+) \((\S+)\)$", r.stdout, re.M)
check("check --update lists what it wrote", r.returncode == 0 and sorted(n for _, n in updated) == ["shelf", "shelf-budget"], r.stdout + r.stderr)
after = {p.name: p.read_bytes() for p in (suite / "goldens").glob("*.png")}
check("check --update wrote those goldens only", sorted(n for n in after if after[n] != before.get(n)) == ["shelf-budget.png", "shelf.png"]
      and sorted(after) == sorted(before), str(sorted(after)))
check("check --update leaves no temporary file", sorted(p.name for p in (suite / "goldens").iterdir()) == sorted(before), str(list((suite / "goldens").iterdir())))
r = run("check", suite / "suite.json", "--out", out)
check("check: after --update the suite passes", r.returncode == 0 and "5 of 5 cases passed" in r.stdout, r.stdout + r.stderr[-1500:])
r = run("check", suite / "suite.json", "--out", out, "--update=all")
check("check --update=all writes every golden", r.returncode == 0 and len(re.findall(r"^updated ", r.stdout, re.M)) == 5, r.stdout)

# --- a missing golden, and a size that differs
(suite / "goldens" / "gallery-npr.png").unlink()
edit_case(suite, "luxo-gouraud-planar", size="160x120")
r = run("check", suite / "suite.json", "--out", out)
st = status_of(out)
check("check: a missing golden fails", r.returncode == 1 and st["gallery-npr"] == "no golden" and "no golden image" in r.stderr, r.stderr[-1500:])
check("check: the new frame is written beside the missing golden", (suite / "goldens" / "gallery-npr.new.png").is_file() and
      not (suite / "goldens" / "gallery-npr.png").exists())
size_case = next(c for c in results(out)["cases"] if c["name"] == "luxo-gouraud-planar")
check("check: a size mismatch fails in one line", st["luxo-gouraud-planar"] == "failed" and
      size_case["message"] == "the golden is 320x240, the frame 160x120", size_case["message"])
check("check: the other cases still pass", [st[n] for n in ("luxo-phong", "shelf", "shelf-budget")] == ["passed"] * 3, str(st))
root, js, cases = junit(out)
check("junit.xml: counts two failures", (js.get("tests"), js.get("failures"), js.get("errors")) == ("5", "2", "0"), str(js.attrib))
check("junit.xml: the missing golden's type", cases["gallery-npr"].find("failure").get("type") == "no golden")

# --- shards merged equal one run
suite = fresh_suite("shards")
edit_case(suite, "gallery-npr", tess=20)  # one failing case, so that the merge carries a failure too
whole = work / "whole"
run("check", suite / "suite.json", "--out", whole)
parts = []
for k in (1, 2, 3):
    parts.append(work / f"part{k}")
    r = run("check", suite / "suite.json", "--shard", f"{k}/3", "--out", parts[-1])
    check(f"check --shard {k}/3 runs its cases", r.returncode in (0, 1) and (parts[-1] / "shard.json").is_file(), r.stderr[-800:])
merged = work / "merged"
r = run("check", "--merge", *parts, "--out", merged)
check("check --merge: exit 1 for the failing case", r.returncode == 1 and "FAIL gallery-npr" in r.stderr, r.stdout + r.stderr)


def comparable(out):
    rows = results(out)["cases"]
    # Everything but the times: how long a case took, and the budget's planning time in its line.
    return [{k: re.sub(r"planned in [0-9.]+ s", "", v) if k == "drawn_with" else v for k, v in row.items() if k != "seconds"} for row in rows]


check("shards merged equal one run", comparable(merged) == comparable(whole), json.dumps(comparable(merged))[:800])
for row in results(merged)["cases"]:
    for name in ("new_image", "golden_image", "flip_image"):
        if row[name] and (merged / row[name]).read_bytes() != (whole / row[name]).read_bytes():
            check(f"merged image {row[name]}", False, "differs from one run's")
jw, jm = junit(whole)[1], junit(merged)[1]
check("junit.xml of the merge counts as one run's", [jw.get(k) for k in ("tests", "failures", "errors")] == [jm.get(k) for k in ("tests", "failures", "errors")],
      f"{jw.attrib} vs {jm.attrib}")
r = run("check", "--merge", parts[0], parts[1], "--out", work / "merged2")
check("check --merge without every shard is refused", r.returncode == 1 and "2 of 3 shards" in r.stderr, r.stderr)

# --- bad suites: one line each, before the device is touched
bad = work / "bad"
bad.mkdir()
cases_bad = [
    ('{"cases": [{"name": "a", "scene": "luxo", "tesselation": 8}]}', r"bad\.json:1:43: cases\[0\]\.tesselation: 'tesselation' is not a case's key"),
    ('{"cases": [{"name": "a", "tess": 0}]}', r"case 'a': --tess: Value 0 not in range"),
    ('{"cases": [{"name": "a"}, {"name": "a"}]}', r"cases\[1\]\.name: a second case named 'a'"),
    ('{"cases": [{"name": "../x"}]}', r"a case's name is 1 to 100 letters"),
    ('{"cases": []}', r"a suite needs \"cases\""),
    ('{"defaults": {"maxMean": 2}, "cases": [{"name": "a"}]}', r"defaults\.maxMean: a FLIP threshold is a number from 0 to 1"),
    ('{"cases": [{"name": "a", "frames": "0:3"}]}', r"'frames' is not a case's key"),
    ('{"cases": [{"name": "a", "maxFlip": 0.01, "tess": 8}]}', r"excludes"),
    ('{"cases": [{"name": "a", "scene": "nowhere.json"}]}', r"nowhere\.json"),
    ('{"cases": [{"name": "a"}', r"bad\.json:1:"),
    ('{"name": "x"}', r"a suite needs \"cases\""),
    ('{"cases": [{"scene": "luxo"}]}', r"cases\[0\]: a case needs a \"name\""),
    ('{"defaults": {"golden": "g.png"}, "cases": [{"name": "a"}]}', r"defaults\.golden: each case has its own golden"),
    ('{"cases": [{"name": "a", "maxPixels": 2.5}]}', r"maxPixels is a whole number"),
    ('{"cases": [{"name": "a", "glass": 1}]}', r"glass is true or false"),
]
for text, pattern in cases_bad:
    (bad / "bad.json").write_text(text)
    r = run("check", bad / "bad.json", "--out", bad / "out")
    lines = r.stderr.strip().splitlines()
    check(f"a bad suite is refused: {text[:50]}", r.returncode == 1 and len(lines) == 1 and re.search(pattern, lines[0]) is not None, r.stderr)
check("a bad suite writes no report", not (bad / "out" / "index.html").exists())

shutil.rmtree(work, ignore_errors=True)
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("check and compare: all passed")
