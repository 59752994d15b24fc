#!/usr/bin/env python3
"""`motorka bench --compare` against scipy: for pairs of synthetic runs (two bench folders whose
results.json hold known per-frame times), compare.json's U and p must equal
scipy.stats.mannwhitneyu's (two-sided, asymptotic, continuity-corrected) and its ratio interval
the Hodges-Lehmann interval computed here with numpy; the verdicts follow from them.

  compare_stats_test.py MOTORKA
"""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.stats import mannwhitneyu


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def row(n, samples):
    summary = {"median": float(np.median(samples)), "p95": float(np.percentile(samples, 95)),
               "p99": float(np.percentile(samples, 99))}
    return {"device": "test device", "driver": "test driver", "lp_num_threads": "default", "scene": "sphere",
            "shading": "phong", "n": n, "size": "64x48", "shadows": "none", "lamp": "cone", "triangles": 2 * n * n,
            "target_error": 0.0, "adaptive_choice": "", "shadow_density": None, "frames": len(samples),
            "gpu_ms": dict(summary, samples=list(samples)), "cpu_ms": summary, "wall_ms": dict(summary, samples=list(samples)),
            "flip": 0.01, "psnr_db": 40.0, "mae": 0.001, "off_5": 0.0, "peak_loss": None, "predicted_peak_loss": None}


def interval(before, after):
    d = np.sort(np.subtract.outer(np.log(after), np.log(before)).ravel())
    m, n = len(before), len(after)
    c = max(1, math.floor(m * n / 2 - 1.959963984540054 * math.sqrt(m * n * (m + n + 1) / 12)))
    return math.exp(d[c - 1]), math.exp(d[len(d) - c])


def main():
    motorka = sys.argv[1]
    rng = np.random.default_rng(20261218)
    work = Path(tempfile.mkdtemp(prefix="motorka_compare_"))
    cases = []  # (n, before, after): the same, 3% slower with noise, 30% faster, with ties
    for n, scale, count in ((8, 1.0, 40), (16, 1.03, 25), (32, 0.7, 60), (64, 1.0, 12)):
        before = np.round(rng.lognormal(0.0, 0.05, count) * 2.0, 3 if n != 64 else 1)
        after = np.round(rng.lognormal(0.0, 0.05, count + 3) * 2.0 * scale, 3 if n != 64 else 1)
        cases.append((n, before, after))
    for name, index in (("base", 1), ("new", 2)):
        (work / name).mkdir()
        (work / name / "results.json").write_text(json.dumps([row(case[0], case[index].tolist()) for case in cases]))
    result = subprocess.run([motorka, "bench", "--compare", str(work / "base"), str(work / "new"), "--out", str(work / "out")],
                            capture_output=True, text=True)
    if result.returncode != 0:
        fail(f"bench --compare: {result.stderr}")
    rows = json.loads((work / "out" / "compare.json").read_text())
    if len(rows) != len(cases):
        fail(f"{len(rows)} rows compared, {len(cases)} expected")
    for (n, before, after), r in zip(cases, rows):
        test = mannwhitneyu(before, after, alternative="two-sided", method="asymptotic", use_continuity=True)
        low, high = interval(before, after)
        ratio = float(np.median(after) / np.median(before))
        checks = [("U", r["u"], test.statistic), ("p", r["p"], test.pvalue), ("ratio", r["ratio"], ratio),
                  ("low", r["ratio_low"], low), ("high", r["ratio_high"], high)]
        for what, got, want in checks:
            if not math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-12):
                fail(f"N={n}: {what} is {got}, scipy/numpy say {want}")
        verdict = "slower" if test.pvalue < 0.05 and low > 1 else "faster" if test.pvalue < 0.05 and high < 1 else "same"
        if r["change"] != verdict:
            fail(f"N={n}: '{r['change']}', expected '{verdict}'")
        print(f"N={n}: U {r['u']}, p {r['p']:.3g}, ratio {r['ratio']:.3f} [{r['ratio_low']:.3f}, {r['ratio_high']:.3f}] {r['change']}")
    if rows[2]["change"] != "faster":
        fail("30% faster was not marked faster")
    print("bench --compare agrees with scipy")


if __name__ == "__main__":
    main()
