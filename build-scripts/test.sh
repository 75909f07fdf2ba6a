#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every test of SAMBA Studio on a fresh Debian 12 machine (as root): installs what is missing,
# then
#   1. builds the native core, tool and test suites in build/native and runs them with CTest, while
#   2. it builds them again with AddressSanitizer and UndefinedBehaviorSanitizer (clang, build/asan);
#      then runs those, the slow test cases on about a fifth of their cases (tests/native/run_size.h),
#      each with every assertion (any report stops its program and fails the run, leaks included),
#      while it builds the WebAssembly modules and the fuzz targets;
#   3. runs each fuzz target briefly (build-scripts/fuzz.sh);
#   4. packages the page, then runs the WebAssembly tests, the unit tests of the page's modules and
#      the browser tests, two test files at a time.
#
#   build-scripts/test.sh          all of it (README.md, "Running the tests", gives its time)
#   build-scripts/test.sh --full   every suite at full size: the sanitizer run on every case, each
#                                  fuzz target for 60 s, and the solver's property test on 100,000
#                                  random dances (tests/native/test_property.cpp) as well
set -euo pipefail
cd "$(dirname "$0")/.."

full=0
case "${1:-}" in
  "") ;;
  --full) full=1 ;;
  *) echo "test.sh: takes no argument but --full" >&2; exit 2 ;;
esac

bash build-scripts/setup.sh

# A step started in the background ends here: its output is shown, and the run stops if it failed
# (arguments: its pid, its log, what it is). Steps still running when the run stops are stopped.
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
finish() {
  local status=0
  wait "$1" || status=$?
  cat "$2"
  if [ "$status" != 0 ]; then
    echo "test.sh: $3 failed" >&2
    exit "$status"
  fi
}

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release
cmake --build build/native -j2
# The native suites run while the sanitizer build compiles: each fills the core the other leaves idle.
ctest --test-dir build/native --output-on-failure -j2 >build/native-tests.log 2>&1 &
native_tests=$!

cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ -DSAMBA_SANITIZE=ON
cmake --build build/asan -j2 --target samba_tests samba_memory_tests samba_cli_tests samba-choreo
finish "$native_tests" build/native-tests.log "the native suites"
if [ "$full" = 1 ]; then
  # Two halves side by side, one a core; either failing fails the run.
  SAMBA_PROPERTY_FIRST=1 SAMBA_PROPERTY_DANCES=50000 build/native/samba_tests --test-case='property*' &
  first=$!
  SAMBA_PROPERTY_FIRST=50001 SAMBA_PROPERTY_DANCES=50000 build/native/samba_tests --test-case='property*' &
  second=$!
  wait "$first"
  wait "$second"
fi

size=reduced
[ "$full" = 1 ] && size=full
# The sanitizer suites run while the WebAssembly modules and the fuzz targets compile.
SAMBA_TEST_SIZE=$size ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j2 >build/asan-tests.log 2>&1 &
asan_tests=$!
bash build-scripts/build-wasm.sh
cmake --build build/asan -j2 --target fuzz_choreography fuzz_frames fuzz_link
finish "$asan_tests" build/asan-tests.log "the sanitizer suites"

# Each fuzz target for 10 seconds (60 with --full; the long run is in docs/reliability.md), its
# builds done above.
if [ "$full" = 1 ]; then bash build-scripts/fuzz.sh 60; else bash build-scripts/fuzz.sh 10; fi

# dist/, the page packaged as static files, which tests/web/offline.test.mjs serves.
bash build-scripts/package.sh
# The wasm tests compare against build/native/samba-choreo, built above; the unit tests of the
# page's pure modules (tests/unit) run under Node with the WebAssembly core as their oracle. The
# leak test makes 3,000 edits, or 10,000 with --full (tests/web/leaks.test.mjs).
SAMBA_TEST_SIZE=$size node --test --test-concurrency=2 tests/wasm/ tests/unit/ tests/web/
