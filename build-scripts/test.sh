#!/usr/bin/env bash
# Runs every test of SAMBA Studio from a fresh Debian 12 machine (as root): installs what is missing,
# builds the native core, tool and test suites in build/native and runs them with CTest, runs them
# again under the sanitizers (build/asan), runs each fuzz target briefly, then the WebAssembly and
# browser tests.
#
#   build-scripts/test.sh               everything, the solver's property test on 100 random dances
#   build-scripts/test.sh --property    also the property test's full run: 100,000 dances
#                                       (tests/native/test_property.cpp; about 50 minutes on
#                                       two cores)
set -euo pipefail
cd "$(dirname "$0")/.."

bash build-scripts/setup.sh

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release
cmake --build build/native -j2
ctest --test-dir build/native --output-on-failure
if [[ "${1:-}" == "--property" ]]; then
  # Two halves side by side, one a core; either failing fails the run.
  SAMBA_PROPERTY_FIRST=1 SAMBA_PROPERTY_DANCES=50000 build/native/samba_tests --test-case='property*' &
  first=$!
  SAMBA_PROPERTY_FIRST=50001 SAMBA_PROPERTY_DANCES=50000 build/native/samba_tests --test-case='property*' &
  second=$!
  wait "$first"
  wait "$second"
fi

# The same core, tool and test suites once more with AddressSanitizer and UndefinedBehaviorSanitizer
# (clang, build/asan): any report stops its program and fails the run; leaks are reported too.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ -DSAMBA_SANITIZE=ON
cmake --build build/asan -j2 --target samba_tests samba_memory_tests samba_cli_tests samba-choreo
ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j2

# Each fuzz target for 20 seconds (build-scripts/fuzz.sh; the long run is in docs/reliability.md).
bash build-scripts/fuzz.sh 20

# --- WebAssembly and browser tests (added by the web front end) go below this line. ---
bash build-scripts/build-wasm.sh
# dist/, the page packaged as static files, which tests/web/offline.test.mjs serves.
bash build-scripts/package.sh
# The wasm tests compare against build/native/samba-choreo, built above; the unit tests of the
# page's pure modules (tests/unit) run under Node with the WebAssembly core as their oracle.
node --test tests/wasm/ tests/unit/ tests/web/
