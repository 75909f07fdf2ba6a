#!/usr/bin/env bash
# Runs every test of SAMBA Studio from a fresh Debian 12 machine (as root): installs what is missing,
# builds the native core, tool and test suites in build/native, and runs them with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash build-scripts/setup.sh

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release
cmake --build build/native -j2
ctest --test-dir build/native --output-on-failure

# --- WebAssembly and browser tests (added by the web front end) go below this line. ---
bash build-scripts/build-wasm.sh
# The wasm tests compare against build/native/samba-choreo, built above; the unit tests of the
# page's pure modules (tests/unit) run under Node with the WebAssembly core as their oracle.
node --test tests/wasm/ tests/unit/ tests/web/
