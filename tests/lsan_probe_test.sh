#!/usr/bin/env bash
# LeakSanitizer sees leaks in motorka's device code: leak_probe loses a 4096-byte copy of a frame
# it rendered on lavapipe, and the report must name it (and nothing of the driver's).
set -u
probe=$1
out=$("$probe" 2>&1)
status=$?
echo "$out" | tail -n 20
[ "$status" -ne 0 ] || { echo "FAIL: the deliberate leak was not reported (exit 0)"; exit 1; }
echo "$out" | grep -q "Direct leak of 4096 byte(s)" || { echo "FAIL: no report of the 4096-byte leak"; exit 1; }
echo "$out" | grep -q "loseACopyOfTheFrame" || { echo "FAIL: the report does not name the leaking function"; exit 1; }
echo "$out" | grep -q "<unknown module>" && { echo "FAIL: frames of unloaded libraries in the report"; exit 1; }
echo "lsan probe: the deliberate leak was reported"
