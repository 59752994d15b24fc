#!/usr/bin/env python3
"""Files from strangers: every case of the hostile corpus (tests/hostile/make_hostile_corpus.py) ends
in one line on stderr and exit 1, within 2 s and 512 MB, and writes nothing.

usage: hostile_files_test.py MOTORKA

Each case runs `motorka render` with its folder as the working directory and --max-memory 256M (what
a CI job that renders strangers' files sets, docs/reliability.md). The Release build runs under an
address-space limit of 512 MB (RLIMIT_AS); the sanitizer build (MOTORKA_SANITIZED=1) reserves
terabytes of shadow address space, so there the peak resident memory is measured instead.
"""
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

LIMIT_BYTES = 512 << 20
LIMIT_SECONDS = 2.0
HERE = os.path.dirname(os.path.abspath(__file__))


def run_case(motorka, folder, sanitized):
    case = json.load(open(os.path.join(folder, "case.json")))
    out = os.path.join(folder, "out.png")
    budget = [] if "--max-memory" in case["args"] else ["--max-memory", "256M"]
    if case["scene"]:
        command = [motorka, "render", "--scene", case["scene"], "--size", "64x48", "--out", out] + budget + case["args"]
    else:  # another command than render, whole in args
        command = [motorka] + case["args"]

    def limit():
        if not sanitized:
            resource.setrlimit(resource.RLIMIT_AS, (LIMIT_BYTES, LIMIT_BYTES))

    start = time.monotonic()
    child = subprocess.Popen(command, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=limit)
    try:
        stdout, stderr = child.communicate(timeout=LIMIT_SECONDS * 5)
    except subprocess.TimeoutExpired:
        child.kill()
        child.communicate()
        return ["ran past %.0f s" % (LIMIT_SECONDS * 5)], "", LIMIT_SECONDS * 5
    seconds = time.monotonic() - start
    problems = []
    text = stderr.decode(errors="replace")
    lines = text.splitlines()
    if child.returncode != 1:
        problems.append("exit %d, not 1" % child.returncode)
    if len(lines) != 1:
        problems.append("%d lines on stderr, not 1" % len(lines))
    elif "bad_alloc" in text or not re.search(case["expect"], lines[0]):
        problems.append("the line does not match %r" % case["expect"])
    if seconds > LIMIT_SECONDS:
        problems.append("took %.2f s (limit %.0f s)" % (seconds, LIMIT_SECONDS))
    if os.path.exists(out):
        problems.append("wrote its output")
    return problems, (lines[0] if lines else ""), seconds


def main():
    motorka = os.path.abspath(sys.argv[1])
    sanitized = os.environ.get("MOTORKA_SANITIZED") == "1"
    with tempfile.TemporaryDirectory() as root:
        names = subprocess.run([sys.executable, os.path.join(HERE, "hostile", "make_hostile_corpus.py"), root],
                               check=True, capture_output=True, text=True).stdout.split()
        failures = 0
        for name in names:
            before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
            problems, line, seconds = run_case(motorka, os.path.join(root, name), sanitized)
            peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # KiB, the largest child so far
            if sanitized and peak > before and peak * 1024 > LIMIT_BYTES:
                problems.append("peak resident memory %d MiB (limit %d MiB)" % (peak >> 10, LIMIT_BYTES >> 20))
            status = "FAIL" if problems else "ok"
            print("%-4s %-34s %5.2f s  %s" % (status, name, seconds, line[:200]))
            for p in problems:
                print("       " + p)
            failures += bool(problems)
        print("%d cases, %d failed" % (len(names), failures))
        sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
