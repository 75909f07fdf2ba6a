# The WebAssembly build of the core: one Embind file over samba_core, written into web/wasm/ (a build
# artefact, ignored by git) so the static server hands it to the browser next to the front end. The
# bench case generator of samba-choreo is built in too, so benchmarks run the very same inputs.
add_executable(samba_wasm bindings.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../samples/samples.cpp)
target_link_libraries(samba_wasm PRIVATE samba_core)

# -fexceptions: Debian's Emscripten 3.1.6 otherwise turns any C++ throw into a bare number in JS and
# the bindings could not catch a failure and report its message. -ffp-contract=off: no fused
# multiply-add, so the arithmetic matches the native build bit for bit. No "node" environment: this
# Emscripten's Node loader assumes CommonJS (__dirname, require) and fails inside an ES module; Node
# runs the web build as it is when given the .wasm bytes as wasmBinary (see web/samba.js).
# -sDYNAMIC_EXECUTION=0: Embind's JS glue builds its function wrappers without eval or new Function,
# so the page's Content-Security-Policy allows no 'unsafe-eval' (only 'wasm-unsafe-eval').
set(SAMBA_WASM_COMPILE_OPTIONS -O2 -fexceptions -ffp-contract=off)
target_compile_options(samba_wasm PRIVATE ${SAMBA_WASM_COMPILE_OPTIONS})
target_compile_options(samba_core PRIVATE ${SAMBA_WASM_COMPILE_OPTIONS})
target_link_options(samba_wasm PRIVATE
  -O2 -fexceptions --bind
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSambaModule
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,worker -sDYNAMIC_EXECUTION=0)

set_target_properties(samba_wasm PROPERTIES
  OUTPUT_NAME samba-core
  SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../web/wasm)

# The same module with threads (Emscripten pthreads): web/wasm/samba-core-threads.js and its .wasm and
# .worker.js. Its memory is a SharedArrayBuffer, which a page may use only when cross-origin isolated
# (build-scripts/serve.mjs sends the headers); web/worker.js loads it there and samba-core.js
# elsewhere, with the same bits (parallel.h). The core is built again for it: code that shares its
# memory is compiled with atomics. PTHREAD_POOL_SIZE: the threads a solve may use besides its own,
# started with the module (parallel.h kMostWebThreads); STRICT=2: a thread asked beyond them fails
# instead of waiting for ever. Emscripten warns that a growing shared memory slows the JS that reads
# it: the bindings read and write it a few times a solve (the text in, the frames out).
add_library(samba_core_threads STATIC ${SAMBA_CORE_SOURCES})
target_include_directories(samba_core_threads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(samba_core_threads PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(samba_core_threads PRIVATE -Wall -Wextra ${SAMBA_WASM_COMPILE_OPTIONS} -pthread)

add_executable(samba_wasm_threads bindings.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../samples/samples.cpp)
target_link_libraries(samba_wasm_threads PRIVATE samba_core_threads)
target_compile_options(samba_wasm_threads PRIVATE ${SAMBA_WASM_COMPILE_OPTIONS} -pthread)
target_link_options(samba_wasm_threads PRIVATE
  -O2 -fexceptions --bind -pthread
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSambaModule
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sENVIRONMENT=web,worker -sDYNAMIC_EXECUTION=0
  "-sPTHREAD_POOL_SIZE=Math.min(Math.max(navigator.hardwareConcurrency,1),4)-1" -sPTHREAD_POOL_SIZE_STRICT=2)
set_target_properties(samba_wasm_threads PROPERTIES
  OUTPUT_NAME samba-core-threads
  SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../web/wasm)
