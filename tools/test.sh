#!/usr/bin/env bash
# The whole test suite, as CI runs it (after tools/setup.sh):
#   1. the Release build and every ctest (CPU, lavapipe with validation, spirv-val, CLI, demo
#      under Xvfb, the 10,000-frame soak);
#   2. the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer;
#   3. the libFuzzer targets (clang), each for a bounded time from the seed corpus.
# MOTORKA_FUZZ_SECONDS (default 60) sets the fuzzing time per target; MOTORKA_SKIP_SANITIZERS=1
# and MOTORKA_SKIP_FUZZ=1 leave steps 2 and 3 out for a quick local run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
step() { echo; echo "== $*"; }

step "build and test (Release)"
cmake -S . -B build -DMOTORKA_PYTHON=ON >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${MOTORKA_SKIP_SANITIZERS:-0}" != 1 ]; then
  step "build and test with ASan + UBSan"
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOTORKA_SANITIZE=ON >/dev/null
  cmake --build build-sanitize -j"$jobs"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # LeakSanitizer on the CPU tests, and on the device tests (gtest) with the driver and the
  # validation layer preloaded so that their own allocations can be suppressed by name (the tests'
  # ENVIRONMENT, tests/CMakeLists.txt; leak_probe shows a leak in device code is reported). The
  # shell tests run motorka without the leak check: it would preload the driver into Xvfb too.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -L cpu
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE cpu
fi

# One fuzz target: its seed corpus must reach the coverage recorded beside it (a target that goes
# blind, its code under test no longer instrumented, fails here, not only one that crashes), then it
# fuzzes for the set time. A crash prints the libFuzzer report and the input, base64, to reproduce it.
fuzz_target() {
  local target=$1 fuzzer="$PWD/build-fuzz/tests/fuzz/fuzz_$1" corpus found floor seeded log final speed runs
  corpus=$(mktemp -d)
  found=$(mktemp -d)
  cp tests/fuzz/corpus/$target/* "$corpus"/
  floor=$(cat tests/fuzz/corpus/$target.coverage-floor)
  seeded=$("$fuzzer" -runs=0 "$corpus" 2>&1 | sed -nE 's/.*(INITED|DONE) +cov: ([0-9]+).*/\2/p' | tail -n 1)
  echo "fuzz_$target: the seed corpus covers ${seeded:-0} edges (floor $floor)"
  [ "${seeded:-0}" -ge "$floor" ] || { echo "fuzz_$target covers less than its floor: is the code under test instrumented?"; return 1; }
  local dict=() length=()
  [ -f tests/fuzz/$target.dict ] && dict=(-dict="$PWD/tests/fuzz/$target.dict")
  # Scene files and glTF reach their nesting and size bounds only past libFuzzer's default 4 KiB.
  case $target in scene|gltf) length=(-max_len=65536) ;; esac
  log=$(mktemp)
  if ! (cd "$corpus" && "$fuzzer" "${dict[@]}" "${length[@]}" -max_total_time="${MOTORKA_FUZZ_SECONDS:-60}" \
          -rss_limit_mb=2048 -artifact_prefix="$found/" -print_final_stats=1 . >"$log" 2>&1); then
    grep -vE '^#[0-9]+' "$log" | tail -n 40
    for input in "$found"/*; do
      [ -f "$input" ] && { echo "fuzz_$target: the input ($(stat -c %s "$input") bytes), base64:"; head -c 4096 "$input" | base64 -w 0; echo; }
    done
    echo "fuzz_$target found a crash"
    return 1
  fi
  final=$(grep -E ' cov: ' "$log" | tail -n 1 | sed -nE 's/.*cov: ([0-9]+) ft: ([0-9]+).*/\1 edges, \2 features/p')
  speed=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+)/\1/p' "$log")
  runs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$log")
  echo "fuzz_$target: $runs inputs, $speed per second, final coverage $final"
  rm -rf "$corpus" "$found" "$log"
}

if [ "${MOTORKA_SKIP_FUZZ:-0}" != 1 ]; then
  step "fuzz (libFuzzer, ${MOTORKA_FUZZ_SECONDS:-60} s per target, $jobs at a time)"
  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DMOTORKA_FUZZ=ON >/dev/null
  cmake --build build-fuzz -j"$jobs" --target fuzz_obj fuzz_text fuzz_scene fuzz_texture fuzz_gltf
  # The targets run side by side, one per core; each one's report is printed whole when it ends.
  reports=$(mktemp -d)
  failed=0
  running=0
  for target in obj text scene texture gltf; do
    if [ "$running" -ge "$jobs" ]; then
      wait -n || failed=1
      running=$((running - 1))
    fi
    (if fuzz_target "$target" >"$reports/$target" 2>&1; then status=0; else status=1; fi
     cat "$reports/$target"; exit $status) &
    running=$((running + 1))
  done
  while [ "$running" -gt 0 ]; do
    wait -n || failed=1
    running=$((running - 1))
  done
  rm -rf "$reports"
  [ "$failed" = 0 ] || exit 1
fi
echo
echo "all tests passed"
