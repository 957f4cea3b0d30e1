#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (the README's test command; .ci/run runs it):
#   1. build/       the release build and every test;
#   2. build-asan/  the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer
#                   (the render and app tests in a second pass without leak checking: below),
#                   but for the Python module's tests: an instrumented extension cannot load
#                   into the uninstrumented interpreter;
#   3. build-fuzz/  the libFuzzer targets (clang), each run briefly over its corpus (label fuzz).
# Any failing stage fails the script (set -e). OVERCOAT_TEST_STAGES="release asan fuzz" picks
# stages; each fuzz target replays a fixed seed and mutation count (tests/fuzz/CMakeLists.txt),
# OVERCOAT_FUZZ_SECONDS caps its seconds (default 120).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

jobs="$(nproc)"
stages="${OVERCOAT_TEST_STAGES:-release asan fuzz}"
timings=()
stage() {  # stage NAME COMMAND...: runs the command, records its time
  local name="$1" start=$SECONDS
  shift
  echo "=== test.sh: stage $name"
  "$@"
  timings+=("$name $((SECONDS - start)) s")
  echo "=== test.sh: stage $name passed in $((SECONDS - start)) s"
}

release() {
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$jobs"
  ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900
}

asan() {
  # float-cast-overflow: GCC's "undefined" leaves it out. vptr, null and alignment are left
  # out: they tripled the stage's compile time, ASan itself reports a null dereference, and
  # x86 loads do not fault on alignment (docs/hardening.md, "The asan stage's checks").
  # A unity build (CMake joins each target's sources, 8 to a file): nlohmann's, CLI11's and
  # OpenVDB's templates are instrumented once per batch instead of once per file. The
  # release stage builds file by file, so a missing include still fails CI.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
    -DOVERCOAT_SANITIZE=address,undefined,float-cast-overflow -DOVERCOAT_NO_SANITIZE=vptr,null,alignment \
    -DOVERCOAT_BUILD_BENCH=OFF -DOVERCOAT_BUILD_PYTHON=OFF
  cmake --build build-asan -j"$jobs"
  # lsan.supp: third-party leaks only (each entry says whose and why).
  ASAN_OPTIONS="detect_leaks=1" \
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1800 -LE "render|app"
  # The renderer and the app host Mesa (OSMesa, EGL, GLX under Xvfb), whose drivers are
  # loaded and unloaded at run time: their leaks come from modules LSan can no longer name,
  # so no suppression can match them. These tests run with leak checking off; ASan's memory
  # errors and UBSan stay fatal.
  ASAN_OPTIONS="detect_leaks=0" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1800 -L "render|app"
}

fuzz() {
  # Unity batches here too (as the asan stage): the instrumented libraries build faster, and
  # the targets, one process each on a fixed seed and mutation count, run side by side.
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DOVERCOAT_FUZZ=ON -DCMAKE_UNITY_BUILD=ON \
    -DOVERCOAT_FUZZ_SECONDS="${OVERCOAT_FUZZ_SECONDS:-120}"
  cmake --build build-fuzz -j"$jobs"
  ctest --test-dir build-fuzz --output-on-failure -j"$jobs" -L fuzz
}

for s in $stages; do
  case "$s" in
    release | asan | fuzz) stage "$s" "$s" ;;
    *) echo "test.sh: unknown stage '$s' (expected release, asan, fuzz)" >&2; exit 2 ;;
  esac
done
echo "=== test.sh: all stages passed: ${timings[*]/%/;}"
