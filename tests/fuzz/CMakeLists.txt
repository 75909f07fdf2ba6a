# SPDX-License-Identifier: MIT
# The libFuzzer targets (build-scripts/fuzz.sh builds and runs them), in the sanitizer build with clang.
# They link a copy of the core instrumented for libFuzzer's coverage: the test suites link the plain
# samba_core, which runs several times faster without that instrumentation.
add_library(samba_core_fuzz STATIC ${SAMBA_CORE_SOURCES})
target_include_directories(samba_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(samba_core_fuzz PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(samba_core_fuzz PRIVATE -fsanitize=fuzzer-no-link)
target_precompile_headers(samba_core_fuzz PRIVATE ${SAMBA_PRECOMPILED_HEADERS})

foreach(target fuzz_choreography fuzz_frames fuzz_link)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE samba_core_fuzz)
  target_compile_options(${target} PRIVATE -Wall -Wextra -fsanitize=fuzzer-no-link)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
