#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the WebAssembly modules of the core (src/wasm), without threads and with, and the bench
# cases' module (samba-bench.js, for the benchmarks and tests only), into web/wasm/ with Debian's
# Emscripten.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian's emcc runs its JS tools with the system Node and finds acorn and friends only there.
export NODE_PATH=/usr/share/nodejs

# Emscripten's toolchain file hides host packages from find_package. Eigen's config only names
# /usr/include/eigen3, so it can be used as it is. nlohmann_json's config would put all of
# /usr/include on the include path, where glibc's headers shadow Emscripten's libc; it gets a config
# of its own here that exposes nothing but the nlohmann/ headers.
deps=build/wasm-deps
mkdir -p "$deps/nlohmann_json/include"
ln -sfn /usr/include/nlohmann "$deps/nlohmann_json/include/nlohmann"
cat > "$deps/nlohmann_json/nlohmann_jsonConfig.cmake" <<'CONFIG'
if(NOT TARGET nlohmann_json::nlohmann_json)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_LIST_DIR}/include")
endif()
CONFIG
cat > "$deps/nlohmann_json/nlohmann_jsonConfigVersion.cmake" <<'CONFIG'
set(PACKAGE_VERSION 3.11.2)
set(PACKAGE_VERSION_COMPATIBLE TRUE)
CONFIG

# Ninja for a new build tree: it links the three modules side by side, where make links one after
# another.
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}
# A unity build, as build-scripts/test.sh makes natively: a third less CPU time.
emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
  -DEigen3_DIR=/usr/share/eigen3/cmake \
  -Dnlohmann_json_DIR="$PWD/$deps/nlohmann_json" \
  -Ddoctest_DIR=/usr/lib/cmake/doctest
cmake --build build/wasm --target samba_wasm samba_wasm_threads samba_bench_wasm -j"$(nproc)"
