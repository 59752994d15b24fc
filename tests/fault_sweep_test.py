#!/usr/bin/env python3
"""Every fallible Vulkan call of a motorka run, failed once, with every error it may return.

A dry run under VK_LAYER_MOTORKA_fault lists the run's fallible calls (K, command, allowed errors)
and keeps its outputs as the reference. Then, for each chosen (K, error), the run is repeated with
call K failed with that error, and must end in one of two ways:
  failed:    a non-zero exit (not a signal, not an abort, within the time limit) and exactly one
             line on stderr, "PREFIX: error: ...", naming a Vulkan command; no validation message
             (the validation layer reports every object left alive at vkDestroyDevice), no
             sanitizer report (LeakSanitizer's, in the sanitizer build);
  recovered: exit 0, every output equal to the reference's, nothing on stderr but progress.
Either way no temporary file is left beside the outputs, and every output there is whole (equal to
the reference's for deterministic runs; for the benchmark, whose timings differ run to run, each
PNG decodes, each JSON parses and each page is complete). Where a run says which frame was lost,
the frames before it are there and equal to the reference's, and none after it is.
No two different failure sites (where in motorka the call failed: MOTORKA_ERROR_SITE_FILE) may
print the same line.

usage: fault_sweep_test.py RUN --motorka EXE --layer-dir DIR [--stride S] [--offset O] [--jobs J]
                           [--preload LIBS] [--keep DIR]
RUN: render_map, render_planar, frames, bench, error_map, hello_scene (--motorka names the
hello_scene program then), or demo (under Xvfb).
--stride S: fail every S-th (K, error) pair (1: all of them). --preload: LD_PRELOAD for the runs
(the sanitizer build's leak check).
"""
import argparse
import concurrent.futures
import filecmp
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.dom.minidom

TIMEOUT_S = 120
RUNS = {
    # name: (arguments, deterministic outputs, error prefix)
    "render_map": (["render", "--size", "96x72", "--shadows", "map", "--glass", "--out", "out/luxo.png"], True, "motorka"),
    "render_planar": (["render", "--size", "96x72", "--shadows", "planar", "--glass", "--lamp-shadow", "map",
                       "--out", "out/luxo.png"], True, "motorka"),
    "frames": (["render", "--size", "64x48", "--frames", "0:4", "--out", "out/frame_%04d.png"], True, "motorka"),
    "bench": (["bench", "--scenes", "sphere", "--modes", "phong,gouraud", "--tessellations", "4", "--sizes", "48x36",
               "--frames", "2", "--warm-up", "0", "--rounds", "1", "--no-adaptive", "--no-engine-costs", "--out", "out/bench"], False, "motorka"),
    "error_map": (["render", "--size", "48x36", "--error-map", "out/error.png", "--out", "out/luxo.png"], True, "motorka"),
    "hello_scene": (["out/hello.png"], True, "hello_scene"),
    # The scripted session (resizes, a minimize and restore, vsync off and on) for 10 frames, the
    # overlay on. Its frame times show in the overlay: the screenshot is compared outside it.
    "demo": (["demo", "--script", "--frames", "10", "--hud", "--size", "160x120", "--screenshot", "out/last.png"],
             False, "motorka"),
}
# Progress, not messages: "motorka: frame 3 of 0-3", the benchmark's bar "[####...] 1/2 ... ETA 0s".
PROGRESS = re.compile(r"^(motorka: frame \d+ of \d+-\d+$|\[[#.]+\] \d+/\d+ .*ETA)")


def environment(args, log, at=None, error=None, site=None):
    env = {k: v for k, v in os.environ.items() if not k.startswith("MOTORKA_FAULT")}
    system_layers = [d for d in ("/usr/local/share/vulkan/explicit_layer.d", "/usr/share/vulkan/explicit_layer.d")
                     if os.path.isdir(d)]
    env["VK_LAYER_PATH"] = ":".join([args.layer_dir] + system_layers)
    # The fault layer first: above the validation layer, so that what it fails never reaches it.
    env["VK_INSTANCE_LAYERS"] = "VK_LAYER_MOTORKA_fault"
    env["MOTORKA_VALIDATION"] = "1"
    env["MOTORKA_PIPELINE_CACHE"] = "off"  # every run makes the same calls
    env["MOTORKA_FAULT_LOG"] = log
    # Mesa's implicit device-selection layer sits above the fault layer and reads what a failed call
    # of its own left undefined (it crashes in strcmp): it is off, so that the sweep tries motorka.
    env["NODEVICE_SELECT"] = "1"
    if at is not None:
        env["MOTORKA_FAULT_AT"] = str(at)
        env["MOTORKA_FAULT_RESULT"] = error
    if site:
        env["MOTORKA_ERROR_SITE_FILE"] = site
    if args.preload:
        preload = args.preload.split(":")
        if args.run == "demo":
            # The validation layer exports vkGetInstanceProcAddr: preloaded, it is what GLFW finds
            # in place of the loader's, and GLFW then sees no window support.
            preload = [p for p in preload if "VkLayer_khronos_validation" not in p]
        env["LD_PRELOAD"] = ":".join(preload)  # motorka's alone: not the X server's
    if args.display:
        env["DISPLAY"] = args.display
    env.pop("WAYLAND_DISPLAY", None)
    return env


def command(args):
    extra, _, _ = RUNS[args.run]
    return [args.motorka] + extra


def start_x_server():
    """One Xvfb for the whole sweep (the runs share it); its display, and the process."""
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as f:
        display = f.readline().strip()
    if not display:
        sys.exit("fault_sweep_test: Xvfb did not start (tools/setup.sh installs xvfb)")
    return ":" + display, server


def run_once(args, at=None, error=None):
    for attempt in range(3):
        result = attempt_once(args, at, error)
        # The shared X server may refuse a connection now and then (not motorka's doing): again.
        if "cannot open a window" not in result["stderr"] or result["calls"]:
            return result
        shutil.rmtree(result["work"], ignore_errors=True)
    return result


def attempt_once(args, at, error):
    work = tempfile.mkdtemp(prefix=f"fault_{args.run}_")
    os.makedirs(os.path.join(work, "out"))
    log = os.path.join(work, "calls.log")
    site = os.path.join(work, "site.txt")
    try:
        out = subprocess.run(command(args), cwd=work, env=environment(args, log, at, error, site),
                             capture_output=True, text=True, timeout=TIMEOUT_S)
        rc, stdout, stderr = out.returncode, out.stdout, out.stderr
    except subprocess.TimeoutExpired as e:
        rc, stdout, stderr = "timeout", "", (e.stderr or b"").decode(errors="replace")
    calls = [l.split("\t") for l in open(log).read().splitlines()] if os.path.exists(log) else []
    return {"work": work, "rc": rc, "stdout": stdout, "stderr": stderr, "calls": calls,
            "site": open(site).read().strip() if os.path.exists(site) else ""}


def files_of(folder):
    found = []
    for root, _, names in os.walk(folder):
        found += [os.path.relpath(os.path.join(root, n), folder) for n in names]
    return sorted(found)


def whole(path):
    """Why a file of a non-deterministic run is not whole, or None."""
    try:
        if path.endswith(".png"):
            from PIL import Image
            with Image.open(path) as im:
                im.load()
        elif path.endswith(".json"):
            json.load(open(path))
        elif path.endswith(".svg"):
            xml.dom.minidom.parse(path)
        elif path.endswith(".html"):
            if "</html>" not in open(path).read():
                return "an unfinished page"
        elif os.path.getsize(path) == 0 or not open(path, "rb").read().endswith(b"\n"):
            return "empty or cut short"
    except Exception as e:  # noqa: BLE001 - any failure to read it means it is not whole
        return f"does not read back ({e})"
    return None


def demo_summary(stdout):
    """The demo's closing line without its swapchain count (a recovery recreates it once more), and
    the overlay's rectangle."""
    summary = [re.sub(r", \d+ swapchain recreations|, screenshot .*", "", l) for l in stdout.splitlines() if l.startswith("demo: ")]
    box = [tuple(int(v) for v in l.split(": ")[1].split(",")) for l in stdout.splitlines() if l.startswith("overlay: ")]
    return summary, box[-1] if box else None


def demo_frames_differ(reference, result):
    """After a recovery the session ends as the reference's did: the same frame count, time and size,
    and the same last frame outside the overlay (whose frame times differ run to run)."""
    from PIL import Image
    want, box = demo_summary(reference["stdout"])
    got, _ = demo_summary(result["stdout"])
    if got != want:
        return [f"the session ended as {got}, not {want}"]
    a = Image.open(os.path.join(reference["work"], "out/last.png")).convert("RGB")
    b = Image.open(os.path.join(result["work"], "out/last.png")).convert("RGB")
    if a.size != b.size:
        return [f"the last frame is {b.size}, not {a.size}"]
    pa, pb = a.load(), b.load()
    x0, y0, x1, y1 = box or (0, 0, -1, -1)
    differ = sum(1 for y in range(a.size[1]) for x in range(a.size[0])
                 if not (x0 <= x <= x1 and y0 <= y <= y1) and pa[x, y] != pb[x, y])
    return [f"the last frame differs from the reference's in {differ} pixels outside the overlay"] if differ else []


def stderr_lines(text):
    lines = [l for l in re.split(r"[\r\n]+", text) if l.strip()]
    return [l for l in lines if not PROGRESS.match(l)]


def judge(args, reference, result, k, name, error):
    """The problems of one faulted run (a list of strings), and how it ended."""
    problems = []
    _, deterministic, prefix = RUNS[args.run]
    rc, lines = result["rc"], stderr_lines(result["stderr"])
    injected = [c for c in result["calls"] if len(c) > 2 and c[2].startswith("failed with")]
    if injected != [[str(k), name, "failed with " + error]]:
        problems.append(f"the layer failed {injected}, not call {k}")
    if rc == "timeout":
        return [f"hung (no exit in {TIMEOUT_S} s)"], "hang"
    if isinstance(rc, int) and (rc < 0 or rc in (134, 139)):
        problems.append(f"crashed (exit {rc})")
    text = result["stderr"]
    for marker in ("validation:", "LeakSanitizer", "AddressSanitizer", "runtime error:", "Assertion", "terminate called"):
        if marker in text:
            problems.append(f"stderr has '{marker}'")
    outcome = "recovered" if rc == 0 else "failed"
    if rc == 0:
        if lines:
            problems.append(f"exit 0 but stderr says {lines}")
    elif not problems:
        if len(lines) != 1:
            problems.append(f"{len(lines)} lines on stderr, not one")
        elif not lines[0].startswith(prefix + ": error: ") or not re.search(r"\bvk[A-Z]\w+|Vulkan", lines[0]):
            problems.append("the line does not name a Vulkan command")

    out, ref = os.path.join(result["work"], "out"), os.path.join(reference["work"], "out")
    made, expected = files_of(out), set(files_of(ref))
    lost = re.search(r"frame (\d+) of", lines[0]) if lines and rc != 0 else None
    for f in made:
        if re.match(r"^\..*\.tmp$", os.path.basename(f)):
            problems.append(f"temporary file {f} left")
        elif f not in expected:
            problems.append(f"{f} is not among the reference's outputs")
        elif deterministic and not filecmp.cmp(os.path.join(out, f), os.path.join(ref, f), shallow=False):
            problems.append(f"{f} differs from the reference's (half written?)")
        elif not deterministic and whole(os.path.join(out, f)):
            problems.append(f"{f}: {whole(os.path.join(out, f))}")
    if rc == 0 and set(made) != expected:
        problems.append(f"recovered but wrote {made}, not {sorted(expected)}")
    if rc == 0 and args.run == "demo" and not problems:
        problems += demo_frames_differ(reference, result)
    if lost:
        frame = int(lost.group(1))
        frames = {f for f in made if re.match(r"frame_\d+\.png$", f)}
        want = {f"frame_{i:04d}.png" for i in range(frame)}
        if frames != want:
            problems.append(f"frame {frame} lost, but the frames left are {sorted(frames)}")
    return problems, outcome


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", choices=sorted(RUNS))
    p.add_argument("--motorka", required=True)
    p.add_argument("--layer-dir", required=True)
    p.add_argument("--stride", type=int, default=1)
    p.add_argument("--offset", type=int, default=0)
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--preload", default="")
    p.add_argument("--keep", help="copy the work folders of failing runs here")
    args = p.parse_args()
    args.motorka, args.layer_dir = os.path.abspath(args.motorka), os.path.abspath(args.layer_dir)
    args.stride = int(os.environ.get("MOTORKA_FAULT_STRIDE", args.stride))  # 1: the whole sweep
    args.display, server = start_x_server() if args.run == "demo" else (None, None)
    try:
        return sweep(args)
    finally:
        if server:
            server.terminate()
            server.wait()


def sweep(args):

    reference = run_once(args)
    if reference["rc"] != 0 or stderr_lines(reference["stderr"]) and args.run != "demo":
        sys.exit(f"{args.run}: the run without a fault failed (exit {reference['rc']}):\n{reference['stderr']}")
    calls = [c for c in reference["calls"] if len(c) >= 3]
    if not calls:
        sys.exit(f"{args.run}: the fault layer counted no calls: is it loaded ({args.layer_dir})?")
    pairs = [(int(c[0]), c[1], e) for c in calls for e in c[2].split(",")]
    chosen = pairs[args.offset::args.stride]
    if args.run == "frames":  # a device lost in every frame's submission and wait, whatever the stride
        chosen += [q for q in pairs if q[2] == "VK_ERROR_DEVICE_LOST" and q[1] in ("vkQueueSubmit2", "vkWaitForFences")
                   and q not in chosen]
    print(f"{args.run}: {len(calls)} fallible calls, {len(pairs)} (call, error) pairs; failing {len(chosen)} "
          f"(stride {args.stride})", flush=True)

    failures, outcomes, lines, recovered = [], {"failed": 0, "recovered": 0, "hang": 0}, {}, {}

    def one(pair):
        k, name, error = pair
        result = run_once(args, k, error)
        problems, outcome = judge(args, reference, result, k, name, error)
        return pair, result, problems, outcome

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for done, (pair, result, problems, outcome) in enumerate(pool.map(one, chosen), start=1):
            outcomes[outcome] += 1
            k, name, error = pair
            if outcome == "recovered":
                recovered[name] = recovered.get(name, 0) + 1
            text = stderr_lines(result["stderr"])
            if result["rc"] != 0 and len(text) == 1 and result["site"]:
                lines.setdefault(text[0], set()).add(result["site"])
            if problems:
                failures.append(f"K={k} {name} {error}: " + "; ".join(problems) +
                                ("\n    stderr: " + result["stderr"].strip().replace("\n", "\n            ")
                                 if result["stderr"].strip() else ""))
                if args.keep:
                    shutil.copytree(result["work"], os.path.join(args.keep, f"{args.run}_{k}_{error}"), dirs_exist_ok=True)
            shutil.rmtree(result["work"], ignore_errors=True)
            if done % 50 == 0:
                print(f"  {done}/{len(chosen)}", flush=True)
    shutil.rmtree(reference["work"], ignore_errors=True)
    for line, sites in sorted(lines.items()):
        if len(sites) > 1:
            failures.append(f"{len(sites)} failure sites print the same line ({', '.join(sorted(sites))}): {line}")

    print(f"{args.run}: {outcomes['failed']} failed cleanly, {outcomes['recovered']} recovered, "
          f"{len(lines)} distinct error lines, {len(failures)} problems")
    if recovered:
        print("  recovered from: " + ", ".join(f"{n} x{c}" for n, c in sorted(recovered.items())))
    if failures:
        print("\n".join(failures[:60]))
        if len(failures) > 60:
            print(f"... and {len(failures) - 60} more")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
