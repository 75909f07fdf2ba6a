#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every test of SAMBA Studio on a fresh Debian 12 machine (as root): installs what is missing,
# then, side by side (the builds and suites fill the cores that the others leave idle),
#   1. builds the native core, tool and test suites in build/native and runs them with CTest;
#   2. builds them again with AddressSanitizer and UndefinedBehaviorSanitizer (clang, build/asan),
#      with the fuzz targets, and runs the suites, the slow test cases on about a fifth of their
#      cases (tests/native/run_size.h), each with every assertion (any report stops its program and
#      fails the run, leaks included);
#   3. builds the WebAssembly modules;
# then
#   4. runs each fuzz target briefly (build-scripts/fuzz.sh);
#   5. packages the page, then runs the WebAssembly tests, the unit tests of the page's modules and
#      the browser tests, two test files at a time.
#
#   build-scripts/test.sh          all of it (README.md, "Running the tests", gives its time)
#   build-scripts/test.sh --full   every suite at full size: the sanitizer run on every case, each
#                                  fuzz target for 60 s, and the solver's property test on 100,000
#                                  random dances (tests/native/solver/test_property.cpp) as well
set -euo pipefail
cd "$(dirname "$0")/.."

full=0
case "${1:-}" in
  "") ;;
  --full) full=1 ;;
  *) echo "test.sh: takes no argument but --full" >&2; exit 2 ;;
esac

bash build-scripts/setup.sh

size=reduced
[ "$full" = 1 ] && size=full
# Ninja for the build trees made here: it builds every target asked for in one graph, where make
# builds one target after another. A tree made before with another generator keeps it.
export CMAKE_GENERATOR=Ninja
# Unity builds (CMake joins a target's sources, eight to a file): Eigen's templates are then
# instantiated and optimised once for eight files instead of once for each, which takes about a
# quarter less CPU time for each tree (README.md, "Running the tests"). A file that forgets an
# include another file of its batch makes is not caught here, only in a tree of one file a unit.
unity=-DCMAKE_UNITY_BUILD=ON
mkdir -p build

native_suites() {
  cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release "$unity"
  cmake --build build/native -j2
  ctest --test-dir build/native --output-on-failure -j2
}
sanitizer_suites() {
  cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ -DSAMBA_SANITIZE=ON "$unity"
  cmake --build build/asan -j2 --target samba_tests samba_memory_tests samba_cli_tests samba-choreo \
    fuzz_choreography fuzz_frames fuzz_link
  SAMBA_TEST_SIZE=$size ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build/asan --output-on-failure -j2
}
# The property test's 100,000 dances (--full) in two halves.
property_half() {
  SAMBA_PROPERTY_FIRST=$1 SAMBA_PROPERTY_DANCES=50000 build/native/samba_tests --test-case='property*'
}

# The steps below run side by side: each one's output goes to its log and is shown when it ends;
# when one fails the run stops, and so do the steps still running (each has a process group of its
# own, so that all its processes stop).
set -m
declare -A logs names
trap 'for pid in "${!logs[@]}"; do kill -- "-$pid" 2>/dev/null || true; done' EXIT
begin() { # NAME LOG COMMAND...
  local name=$1 log=$2
  shift 2
  "$@" >"$log" 2>&1 &
  logs[$!]=$log
  names[$!]=$name
}
# Waits for the next step to end; sets ended to its name.
next() {
  local pid status=0
  wait -n -p pid "${!logs[@]}" || status=$?
  cat "${logs[$pid]}"
  if [ "$status" != 0 ]; then
    echo "test.sh: ${names[$pid]} failed" >&2
    exit "$status"
  fi
  ended=${names[$pid]}
  unset "logs[$pid]" "names[$pid]"
}

begin "the native build and suites" build/native.log native_suites
begin "the sanitizer build and suites" build/asan.log sanitizer_suites
begin "the WebAssembly build" build/wasm.log bash build-scripts/build-wasm.sh
while [ ${#logs[@]} -gt 0 ]; do
  next
  if [ "$full" = 1 ] && [ "$ended" = "the native build and suites" ]; then
    begin "the property test's first half" build/property-1.log property_half 1
    begin "the property test's second half" build/property-2.log property_half 50001
  fi
done

# Each fuzz target for 10 seconds (60 with --full; the long run is in docs/reliability.md), built
# above.
if [ "$full" = 1 ]; then bash build-scripts/fuzz.sh 60; else bash build-scripts/fuzz.sh 10; fi

# dist/, the page packaged as static files, which tests/web/offline.test.mjs serves.
bash build-scripts/package.sh
# The wasm tests compare against build/native/samba-choreo, built above; the unit tests of the
# page's pure modules (tests/unit) run under Node with the WebAssembly core as their oracle. The
# leak test makes 3,000 edits, or 10,000 with --full (tests/web/leaks.test.mjs).
SAMBA_TEST_SIZE=$size node --test --test-concurrency=2 tests/wasm/ tests/unit/ tests/web/
