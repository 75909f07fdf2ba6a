# SPDX-License-Identifier: MIT
# SAMBA Studio: the C++17 core (static library samba_core), and natively the samba-choreo tool and
# the test suites; under Emscripten the WebAssembly module of src/wasm instead.
cmake_minimum_required(VERSION 3.16)
project(samba_studio LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# No fused multiply-add: native and WebAssembly builds must round every + - * / the same way, so that
# they compute the same bits.
add_compile_options(-ffp-contract=off)

# SAMBA_SANITIZE: everything built with AddressSanitizer and UndefinedBehaviorSanitizer, stopping at
# the first report (build-scripts/test.sh builds it in build/asan). With clang the core is also
# instrumented for libFuzzer and the fuzz targets of tests/fuzz are built.
# The test programs' own code is built at -O1 there, as the core is: their oracles (dense sampling,
# brute-force assignment, the tree reader's copies) ran 5 to 25 times slower at -O0, which cost
# the sanitizer run far more than the build time -O0 saves.
option(SAMBA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(SAMBA_FUZZ OFF)
set(SAMBA_TEST_OPTIONS -Wall -Wextra)
if(SAMBA_SANITIZE)
  add_compile_options(-O1 -fno-omit-frame-pointer -fsanitize=address,undefined
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(SAMBA_FUZZ ON)
    # File and line in reports at a fraction of the build time of full debug information.
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB SAMBA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*/*.cpp)
# The library headers nearly every file includes, precompiled once per target: parsing them took
# about a second of each file's compiling.
set(SAMBA_PRECOMPILED_HEADERS <Eigen/Core> <algorithm> <array> <cmath> <functional> <string> <vector>)
# The core as a static library (the WebAssembly build makes a second one, with threads).
function(add_samba_core name)
  add_library(${name} STATIC ${SAMBA_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/core)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_precompile_headers(${name} PRIVATE ${SAMBA_PRECOMPILED_HEADERS})
endfunction()
add_samba_core(samba_core)
if(NOT EMSCRIPTEN)
  # The passes share their frames and paths among threads (parallel.h).
  find_package(Threads REQUIRED)
  target_link_libraries(samba_core PUBLIC Threads::Threads)
endif()

if(EMSCRIPTEN)
  add_subdirectory(src/wasm)
else()
  find_package(doctest REQUIRED)
  enable_testing()

  add_library(samba_samples STATIC src/samples/samples.cpp src/samples/measures.cpp)
  target_link_libraries(samba_samples PUBLIC samba_core)

  add_executable(samba-choreo src/cli/main.cpp src/cli/bench.cpp src/cli/output.cpp src/cli/read_input.cpp)
  target_link_libraries(samba-choreo PRIVATE samba_core samba_samples)
  target_compile_options(samba-choreo PRIVATE -Wall -Wextra)

  # doctest's main, compiled once for the three test programs.
  add_library(samba_doctest_main OBJECT tests/native/main.cpp)
  target_link_libraries(samba_doctest_main PUBLIC doctest::doctest)
  target_compile_options(samba_doctest_main PRIVATE ${SAMBA_TEST_OPTIONS})

  # The suites mirror src/core's folders (tests/native/<folder>/test_<file>.cpp); their shared
  # helpers stay in tests/native.
  file(GLOB SAMBA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/native/*/test_*.cpp)
  # The oracle of steady powers (Eigen's unsupported MatrixFunctions), compiled once for the suites.
  add_executable(samba_tests ${SAMBA_TEST_SOURCES} tests/native/matrix_oracle.cpp)
  if(SAMBA_SANITIZE)
    # Unoptimised there: clang took 52 s to optimise its templates (26 s at -O0; GCC takes as long
    # either way natively), and the tests call it a few thousand times.
    set_source_files_properties(tests/native/matrix_oracle.cpp PROPERTIES COMPILE_OPTIONS -O0 SKIP_PRECOMPILE_HEADERS ON)
  endif()
  target_link_libraries(samba_tests PRIVATE samba_core samba_samples samba_doctest_main)
  target_include_directories(samba_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/native)
  target_compile_options(samba_tests PRIVATE ${SAMBA_TEST_OPTIONS})
  target_compile_definitions(samba_tests PRIVATE SAMBA_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/seeds")
  target_precompile_headers(samba_tests PRIVATE ${SAMBA_PRECOMPILED_HEADERS} <doctest/doctest.h> <random>)
  # One CTest test per test file (doctest's --source-file filter), so that `ctest -j` spreads them
  # over the cores.
  foreach(source ${SAMBA_TEST_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_test(NAME ${name} COMMAND samba_tests "--source-file=*/${name}.cpp")
  endforeach()

  # Counts every allocation of its own process (tests/memory), so it is a program of its own.
  add_executable(samba_memory_tests tests/memory/test_memory.cpp)
  target_link_libraries(samba_memory_tests PRIVATE samba_core samba_samples samba_doctest_main)
  target_compile_options(samba_memory_tests PRIVATE ${SAMBA_TEST_OPTIONS})
  add_test(NAME samba_memory_tests COMMAND samba_memory_tests)

  # The command-line tests run the built samba-choreo (exit codes, messages, files, pipes).
  add_executable(samba_cli_tests tests/cli/test_cli.cpp)
  target_link_libraries(samba_cli_tests PRIVATE samba_core samba_samples samba_doctest_main)
  target_compile_options(samba_cli_tests PRIVATE ${SAMBA_TEST_OPTIONS})
  target_compile_definitions(samba_cli_tests PRIVATE
                             SAMBA_CHOREO_PATH="$<TARGET_FILE:samba-choreo>"
                             SAMBA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
  add_dependencies(samba_cli_tests samba-choreo)
  add_test(NAME samba_cli_tests COMMAND samba_cli_tests)

  # CTest starts the tests in descending order of COST until it has timed them once: here the seconds
  # the slow ones take under the sanitizers (test_separation takes 42 s natively), so that the longest
  # start first and both cores stay busy to the end.
  set(SAMBA_TEST_COSTS test_samba 38 test_separation 24 test_choreography_stream 21 samba_cli_tests 20
                       test_motion_performable 12 test_choreography_json 11 test_property 10
                       samba_memory_tests 10 test_assignment 6 test_proof 5)
  while(SAMBA_TEST_COSTS)
    list(POP_FRONT SAMBA_TEST_COSTS name cost)
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endwhile()

  if(SAMBA_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
