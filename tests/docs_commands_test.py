#!/usr/bin/env python3
"""Every motorka command that README.md and docs/ show, run as the page shows it.

Each fenced block that holds a `./build/motorka` command is run with bash (and each Python block
that imports motorka with Debian's python3 and this build's module), in order, in a work
folder of its page (the repository's scenes/, examples/ and tools/ linked into it), and must exit
0 with what it names written: each --out, --error-map and --screenshot (a PNG, a frame pattern's
frames, a bench folder's results.md), and each documented mean FLIP ("# mean FLIP 0.0788") within
2% (+-0.0002) of what the command prints. `./build/motorka` is a wrapper around the binary under
test that turns on the validation layer (a message fails the command) and bounds the work that
would otherwise run until someone stops it:

- `demo` runs under Xvfb and stops after 3 frames (--frames 3);
- a `bench` sweep runs with --quick --no-engine-costs (the full sweep takes hours; bench --merge,
  --compare and --mesh run as written);
- the README's first command runs without its setup and build (this build is the one under test),
  once under Xvfb and once with no display, where it must fall back to the headless PNG;
- parallel's remote hosts (`--sshlogin host1,host2,:`) become the local machine (`:`), and a Slurm
  job runs as task 1 of its --array.

Not run, and why: the blocks that compare with the peers (tools/peer/: vkmark is built from its
source, which CI does not have) and the profile of a Mesa built with symbols (perf record), which
docs/performance.md describes for a developer's machine. The library's commands (docs/library.md)
are run by the install_and_example test.

  docs_commands_test.py MOTORKA SOURCE_DIR
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

NOT_RUN = [("tools/peer/", "needs vkmark built from its source"),
           ("perf record", "profiles a Mesa built with symbols")]
MAIN_PREFIX = re.compile(r'^bash tools/setup\.sh && cmake -S \. -B build( -DMOTORKA_PYTHON=ON)? && cmake --build build -j"\$\(nproc\)" && ')

WRAPPER = r'''#!/usr/bin/env bash
real=%(real)s
if [ "$1" = demo ]; then
  shift
  if [ -n "${DOCS_TEST_NO_DISPLAY:-}" ]; then
    exec env -u DISPLAY -u WAYLAND_DISPLAY "$real" --validation demo "$@" --frames 3
  fi
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$real" --validation demo "$@" --frames 3
fi
if [ "$1" = bench ] && [[ " $* " != *" --merge "* && " $* " != *" --mesh "* && " $* " != *" --compare "* ]]; then
  extra=(--no-engine-costs)
  [[ " $* " == *" --quick "* ]] || extra+=(--quick)
  exec "$real" --validation "$@" "${extra[@]}"
fi
exec "$real" --validation "$@"
'''


def blocks(page):
    """(first line number, language, lines) of each fenced block."""
    found, inside, lang, start, lines = [], False, "", 0, []
    for number, line in enumerate(page.read_text().splitlines(), 1):
        if line.startswith("```"):
            if inside:
                found.append((start, lang, lines))
            else:
                lang, start, lines = line[3:].strip(), number + 1, []
            inside = not inside
        elif inside:
            lines.append(line)
    return found


def joined(lines):
    """The block's commands with their continuation lines joined."""
    out, current = [], ""
    for line in lines:
        if line.rstrip().endswith("\\"):
            current += line.rstrip()[:-1] + " "
        else:
            out.append(current + line)
            current = ""
    return out


def expected_outputs(command):
    """The files a motorka command line names, with what each must be."""
    code = command.split(" #", 1)[0]
    try:
        words = shlex.split(code)
    except ValueError:
        return []
    if "./build/motorka" not in words:
        return []
    i = words.index("./build/motorka")
    args = words[i + 1:]
    values = words[words.index(":::") + 1:] if ":::" in words else [""]
    if ":::" in args:
        args = args[:args.index(":::")]
    sub = args[0] if args else ""
    outs = []
    for flag in ("--out", "-o", "--error-map", "--screenshot", "--map"):
        if flag in args and args.index(flag) + 1 < len(args):
            kind = sub if sub in ("bench", "check") and flag in ("--out", "-o") else "image"
            outs.append((kind, args[args.index(flag) + 1]))
    if sub == "render" and not any(f in args for f in ("--out", "-o")):
        scene = args[args.index("--scene") + 1] if "--scene" in args else "luxo"
        outs.append(("image", Path(scene).stem + ("_%04d.png" if "--frames" in args else ".png")))
    return [(kind, out.replace("{}", value)) for kind, out in outs for value in values]


def check_output(work, kind, name):
    if kind == "bench":
        return None if (work / name / "results.md").is_file() else f"{name}/results.md was not written"
    if kind == "check":
        return None if (work / name / "index.html").is_file() and (work / name / "junit.xml").is_file() else f"{name}/index.html was not written"
    if re.search(r"%0?\d*d", name):
        pattern = re.sub(r"%0?\d*d", "*", name)
        return None if list(work.glob(pattern)) else f"no frames {name}"
    path = work / name
    if not path.is_file():
        return f"{name} was not written"
    return None if path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" else f"{name} is not a PNG"


def run_block(work, script, env, label):
    result = subprocess.run(["bash", "-e", "-c", script], cwd=work, env=env, capture_output=True, text=True,
                            timeout=900)
    if result.returncode != 0:
        return None, f"{label}: exit {result.returncode}\n{script}\n--- stdout\n{result.stdout[-3000:]}\n--- stderr\n{result.stderr[-3000:]}"
    return result.stdout, None


def run_python_block(work, lines, env, label, motorka, failures):
    """A page's Python that imports motorka, run by Debian's python3 with the build's module, if
    the build has one (-DMOTORKA_PYTHON=ON). Returns how many blocks ran (0 or 1)."""
    module = Path(motorka).parent / "python"
    if not (module / "motorka" / "__init__.py").is_file():
        print(f"not run: {label} (this build has no Python module)")
        return 0
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    result = subprocess.run([python, "-c", "\n".join(lines)], cwd=work, env=dict(env, PYTHONPATH=str(module), MOTORKA_VALIDATION="1"),
                            capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        failures.append(f"{label}: exit {result.returncode}\n--- stderr\n{result.stderr[-3000:]}")
    print(f"ran {label}: python")
    return 1


def main():
    motorka, source = os.path.abspath(sys.argv[1]), Path(sys.argv[2]).resolve()
    pages = [source / "README.md"] + sorted((source / "docs").rglob("*.md"))
    failures, ran, skipped = [], 0, []
    root = Path(tempfile.mkdtemp(prefix="motorka_docs_"))
    try:
        for page in pages:
            rel = page.relative_to(source)
            work = root / str(rel).replace("/", "_")
            (work / "build").mkdir(parents=True)
            for name in ("scenes", "examples", "tools"):
                (work / name).symlink_to(source / name)
            wrapper = work / "build" / "motorka"
            wrapper.write_text(WRAPPER % {"real": shlex.quote(motorka)})
            wrapper.chmod(0o755)
            env = dict(os.environ, XDG_CACHE_HOME=str(work / "cache"), HOME=str(work),
                       SLURM_ARRAY_TASK_ID="1", SLURM_ARRAY_TASK_COUNT="8")
            for start, lang, lines in blocks(page):
                if lang == "python" and "import motorka" in "\n".join(lines):
                    ran += run_python_block(work, lines, env, f"{rel}:{start}", motorka, failures)
                    continue
                if lang not in ("", "sh", "bash", "shell"):
                    continue
                text = "\n".join(lines)
                if "./build/motorka" not in text:
                    continue
                label = f"{rel}:{start}"
                reason = next((why for key, why in NOT_RUN if key in text), None)
                if reason:
                    skipped.append(f"{label} ({reason})")
                    continue
                commands = [MAIN_PREFIX.sub("", c).replace("--sshlogin host1,host2,:", "--sshlogin :") for c in joined(lines)]
                script = "\n".join(commands)
                main_job = any(MAIN_PREFIX.match(c) for c in joined(lines))
                runs = [(env, label)]
                if main_job:
                    runs.append((dict(env, DOCS_TEST_NO_DISPLAY="1"), label + " (no display)"))
                for run_env, run_label in runs:
                    for old in ("luxo.png",):
                        (work / old).unlink(missing_ok=True)
                    stdout, error = run_block(work, script, run_env, run_label)
                    ran += 1
                    if error:
                        failures.append(error)
                        continue
                    if main_job and "no display" in run_label and not (work / "luxo.png").is_file():
                        failures.append(f"{run_label}: the headless fallback wrote no luxo.png")
                    # The main job writes luxo.png only where the demo cannot open (checked above).
                    for command in [] if main_job else commands:
                        for kind, name in expected_outputs(command):
                            problem = check_output(work, kind, name)
                            if problem:
                                failures.append(f"{run_label}: {problem} by: {command}")
                    documented = [float(m) for m in re.findall(r"# mean FLIP ([0-9.]+)", text)]
                    printed = [float(m) for m in re.findall(r"error map: mean FLIP ([0-9.]+)", stdout)]
                    if len(documented) != len(printed) and documented:
                        failures.append(f"{run_label}: {len(documented)} documented FLIPs, {len(printed)} printed")
                    for want, got in zip(documented, printed):
                        if abs(got - want) > 0.02 * want + 0.0002:
                            failures.append(f"{run_label}: mean FLIP {got} where the page says {want}")
                    print(f"ran {run_label}: {len(commands)} line(s)")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    for s in skipped:
        print(f"not run: {s}")
    if ran < 10:
        failures.append(f"only {ran} blocks ran: the pages' commands were not found")
    for f in failures:
        print("FAIL:", f)
    if failures:
        sys.exit(1)
    print(f"docs commands: {ran} blocks ran, {len(skipped)} not run")


if __name__ == "__main__":
    main()
