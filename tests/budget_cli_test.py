#!/usr/bin/env python3
"""render --max-flip as a user meets it: every bundled scene meets its budget (the measured mean
FLIP printed, and the error map's mean the same), the scene file's "budget" key, a sequence that
measures every K-th frame, --max-flip against --tess, and a budget no frame can meet. The
validation layer is on; any message it prints fails the test (motorka exits 3)."""
import os
import re
import subprocess
import sys
import tempfile

motorka, source = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp()
env = dict(os.environ, MOTORKA_VALIDATION="1", XDG_CACHE_HOME=os.path.join(work, "cache"))
failures = []


def run(*args):
    return subprocess.run([motorka, *args], capture_output=True, text=True, env=env, timeout=300)


def check(what, ok, detail=""):
    if not ok:
        failures.append(f"{what}: {detail}")
        print(f"FAIL {what}: {detail}")


scenes = ["luxo", "gallery", "slice"] + [os.path.join(source, "scenes", f) for f in sorted(os.listdir(os.path.join(source, "scenes")))]
for scene, budget in [(s, e) for s in scenes for e in (0.01, 0.003)]:
    label = f"{os.path.basename(scene)} E={budget}"
    out, emap = os.path.join(work, "f.png"), os.path.join(work, "e.png")
    r = run("render", "--scene", scene, "--size", "320x240", "--time", "2.5", "--max-flip", str(budget), "--error-map", emap, "-o", out)
    check(label, r.returncode == 0, r.stderr.strip()[-400:])
    if r.returncode:
        continue
    measured = re.search(r"--max-flip [0-9.e-]+: mean FLIP ([0-9.]+) measured \(([0-9.]+) predicted\)", r.stdout)
    mapped = re.search(r"error map: mean FLIP ([0-9.]+)", r.stdout)
    check(label + " says its FLIP", measured is not None and mapped is not None, r.stdout)
    if measured and mapped:
        check(label + " meets E", float(measured.group(1)) <= budget, measured.group(0))
        check(label + " error map's mean is the frame's", measured.group(1) == mapped.group(1), r.stdout)
    check(label + " wrote its frame and map", os.path.getsize(out) > 0 and os.path.getsize(emap) > 0)
    print(f"ok {label}: {measured.group(0) if measured else '?'}")

# The scene file's budget, used unless the command line chooses.
with open(os.path.join(source, "scenes", "orrery.json")) as f:
    text = f.read()
r = run("render", "--scene", os.path.join(source, "scenes", "orrery.json"), "--size", "160x120", "-o", os.path.join(work, "plain.png"))
check("a file without a budget", r.returncode == 0 and "--max-flip" not in r.stdout, r.stdout + r.stderr)
own = os.path.join(work, "own.json")
with open(own, "w") as f:
    f.write(text.replace("{", '{"budget": {"maxFlip": 0.004},', 1))
r = run("render", "--scene", own, "--size", "160x120", "-o", os.path.join(work, "own.png"))
check("the file's budget", r.returncode == 0 and "--max-flip 0.004: mean FLIP" in r.stdout, r.stdout + r.stderr)
r = run("render", "--scene", own, "--size", "160x120", "--tess", "8", "-o", os.path.join(work, "own8.png"))
check("--tess over the file's budget", r.returncode == 0 and "--max-flip" not in r.stdout, r.stdout + r.stderr)

# A sequence: frames 0 and 2 measured, frame 1 planned from the model.
r = run("render", "--scene", "luxo", "--size", "160x120", "--frames", "0:3", "--max-flip", "0.006", "--measure-every", "2",
        "-o", os.path.join(work, "seq_%02d.png"))
check("a sequence", r.returncode == 0, r.stderr[-400:])
lines = [l for l in r.stderr.replace("\r", "\n").splitlines() if re.match(r"motorka: frame \d: --max-flip", l)]
check("a line per frame", len(lines) == 3, "\n".join(lines))
if len(lines) == 3:
    check("frames 0 and 2 measured, 1 not", "measured" in lines[0] and "not measured" in lines[1] and "mean FLIP" in lines[2], "\n".join(lines))
check("three frames written", all(os.path.exists(os.path.join(work, f"seq_{k:02d}.png")) for k in range(3)))

# One line for what cannot be.
for what, args in [("--max-flip with --tess", ["--tess", "16"]), ("--max-flip with --shading", ["--shading", "phong"])]:
    r = run("render", "--scene", "slice", "--size", "64x48", "--max-flip", "0.01", *args, "-o", os.path.join(work, "x.png"))
    check(what, r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "excludes" in r.stderr, r.stderr)
r = run("render", "--scene", "slice", "--size", "64x48", "--max-flip", "0", "-o", os.path.join(work, "x.png"))
check("--max-flip 0", r.returncode == 2 and "--max-flip" in r.stderr, r.stderr)
impossible = os.path.join(work, "impossible.png")
r = run("render", "--scene", "luxo", "--size", "160x120", "--max-flip", "0.000001", "-o", impossible)
check("an impossible budget", r.returncode == 1 and "no frame within 1e-06 was found" in r.stderr, r.stderr)
check("an impossible budget writes nothing", not os.path.exists(impossible))

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
