#!/usr/bin/env python3
"""The fault layer's own test, on fault_probe (a tiny program whose calls are counted here by hand).

1. A dry run logs exactly the hand-counted fallible calls, in order, each with the errors vk.xml
   allows it.
2. Failing call K with each allowed error fails that call and no other: the layer logs one failure,
   at K, and the probe sees that error from the call K serves and success from every other.
3. An error the command may not return is not injected.

usage: fault_layer_test.py FAULT_PROBE LAYER_DIR [PRELOAD]
PRELOAD: LD_PRELOAD for the probe (the sanitizer build's, so that LeakSanitizer can name the
driver's own allocations).
"""
import glob
import os
import subprocess
import sys
import tempfile

OOM = "VK_ERROR_OUT_OF_HOST_MEMORY,VK_ERROR_OUT_OF_DEVICE_MEMORY"
# The probe's calls, and the two the loader (1.3.239) makes down the chain on its behalf: before
# vkCreateDevice it lists the device's extensions (count, then list).
HAND_COUNT = [
    ("vkCreateInstance", OOM, "probe"),
    ("vkEnumeratePhysicalDevices", OOM, "probe"),
    ("vkEnumeratePhysicalDevices", OOM, "probe"),
    ("vkEnumerateDeviceExtensionProperties", OOM, "loader"),
    ("vkEnumerateDeviceExtensionProperties", OOM, "loader"),
    ("vkCreateDevice", OOM + ",VK_ERROR_DEVICE_LOST", "probe"),
    ("vkCreateBuffer", OOM, "probe"),
    ("vkCreateBuffer", OOM, "probe"),
    ("vkAllocateMemory", OOM, "probe"),
    ("vkBindBufferMemory", OOM, "probe"),
    ("vkCreateFence", OOM, "probe"),
    ("vkWaitForFences", OOM + ",VK_ERROR_DEVICE_LOST", "probe"),
    ("vkResetFences", "VK_ERROR_OUT_OF_DEVICE_MEMORY", "probe"),
    ("vkDeviceWaitIdle", OOM + ",VK_ERROR_DEVICE_LOST", "probe"),
]
# What the probe prints when nothing fails: its own 12 calls.
PROBE_CALLS = ["vkCreateInstance", "vkEnumeratePhysicalDevices", "vkEnumeratePhysicalDevices", "vkCreateDevice",
               "vkCreateBuffer", "vkCreateBuffer", "vkAllocateMemory", "vkBindBufferMemory", "vkCreateFence",
               "vkWaitForFences", "vkResetFences", "vkDeviceWaitIdle"]


def lavapipe_icd():
    dirs = os.environ.get("XDG_DATA_DIRS", "/usr/local/share:/usr/share").split(":")
    for d in dirs:
        found = sorted(glob.glob(os.path.join(d, "vulkan/icd.d/lvp_icd*.json")))
        if found:
            return found[0]
    sys.exit("fault_layer_test: lavapipe's ICD manifest (mesa-vulkan-drivers) not found")


def run(probe, env, at=None, error=None):
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "calls.log")
        e = dict(env, MOTORKA_FAULT_LOG=log)
        if at is not None:
            e.update(MOTORKA_FAULT_AT=str(at), MOTORKA_FAULT_RESULT=error)
        out = subprocess.run([probe], env=e, capture_output=True, text=True, timeout=60)
        if out.returncode != 0:
            sys.exit(f"fault_probe exited {out.returncode} (K={at}, {error}):\n{out.stderr}")
        lines = [l.split("\t") for l in open(log).read().splitlines()] if os.path.exists(log) else []
        printed = [l.split("\t") for l in out.stdout.splitlines()]
        return lines, printed


def main(probe, layer_dir, preload=""):
    env = dict(os.environ)
    if preload:
        env["LD_PRELOAD"] = preload
    env["VK_LAYER_PATH"] = layer_dir
    env["VK_INSTANCE_LAYERS"] = "VK_LAYER_MOTORKA_fault"
    env["VK_DRIVER_FILES"] = env["VK_ICD_FILENAMES"] = lavapipe_icd()
    # Mesa's implicit device-selection layer would sit above ours and make calls of its own.
    env["NODEVICE_SELECT"] = "1"
    for k in ("MOTORKA_FAULT_AT", "MOTORKA_FAULT_RESULT"):
        env.pop(k, None)
    failures = []

    log, printed = run(probe, env)
    got = [(l[1], l[2]) for l in log]
    want = [(name, errors) for name, errors, _ in HAND_COUNT]
    if got != want:
        failures.append("dry run: the layer counted\n  " + "\n  ".join(map(str, got)) +
                        "\nthe hand count is\n  " + "\n  ".join(map(str, want)))
    if [l[0] for l in log] != [str(i + 1) for i in range(len(log))]:
        failures.append("dry run: the calls are not numbered 1..N in order")
    if [p[0] for p in printed] != PROBE_CALLS or any(p[1] != "VK_SUCCESS" for p in printed):
        failures.append(f"dry run: the probe printed {printed}")
    print(f"dry run: {len(log)} fallible calls ({sum(1 for h in HAND_COUNT if h[2] == 'probe')} the probe's, "
          f"{sum(1 for h in HAND_COUNT if h[2] == 'loader')} the loader's on its behalf)")

    runs = 0
    for k, (name, errors, who) in enumerate(HAND_COUNT, start=1):
        for error in errors.split(","):
            runs += 1
            log, printed = run(probe, env, k, error)
            failed = [l for l in log if len(l) > 2 and l[2].startswith("failed with")]
            if failed != [[str(k), name, "failed with " + error]]:
                failures.append(f"K={k} {error}: the layer failed {failed}")
            bad = [p for p in printed if p[1] != "VK_SUCCESS"]
            if who == "probe":
                # The probe's call K is the one failed, and only it.
                if bad != [[name, error]]:
                    failures.append(f"K={k} {error}: the probe printed {printed}")
            elif len(bad) > 1 or (bad and bad[0][1] != error):
                # The loader may absorb the failure or pass it on through the call it served.
                failures.append(f"K={k} {error} (the loader's call): the probe printed {printed}")

    # vkCreateBuffer may not return VK_ERROR_DEVICE_LOST: asked to, the layer fails nothing.
    k = next(i for i, h in enumerate(HAND_COUNT, start=1) if h[0] == "vkCreateBuffer")
    log, printed = run(probe, env, k, "VK_ERROR_DEVICE_LOST")
    runs += 1
    if any(len(l) > 2 and l[2].startswith("failed") for l in log) or any(p[1] != "VK_SUCCESS" for p in printed):
        failures.append(f"K={k} VK_ERROR_DEVICE_LOST on vkCreateBuffer was injected: {log} {printed}")
    if not any(len(l) > 3 and "not failed" in l[3] for l in log):
        failures.append("the log does not say that the error was not allowed")

    print(f"{runs} runs of fault_probe, each failing one call")
    if failures:
        print("\n".join(failures))
        return 1
    print("every call failed alone, with the error asked for")
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
