# SPDX-License-Identifier: MIT
# The WebAssembly build of the core: one Embind file over the core, written into web/wasm/ (a build
# artefact, ignored by git) so the static server hands it to the browser next to the front end. The
# bench case generator of samba-choreo is a module of its own (samba-bench.js), which the page does
# not load and build-scripts/package.sh does not ship, so benchmarks run the very same inputs.
#
# -fexceptions: Debian's Emscripten 3.1.6 otherwise turns any C++ throw into a bare number in JS and
# the bindings could not catch a failure and report its message. -ffp-contract=off: no fused
# multiply-add, so the arithmetic matches the native build bit for bit. No "node" environment: this
# Emscripten's Node loader assumes CommonJS (__dirname, require) and fails inside an ES module; Node
# runs the web build as it is when given the .wasm bytes as wasmBinary (see web/solver/samba.js).
# -sDYNAMIC_EXECUTION=0: Embind's JS glue builds its function wrappers without eval or new Function,
# so the page's Content-Security-Policy allows no 'unsafe-eval' (only 'wasm-unsafe-eval').
set(SAMBA_WASM_COMPILE_OPTIONS -O2 -fexceptions -ffp-contract=off)
set(SAMBA_WASM_LINK_OPTIONS
  -O2 -fexceptions --bind
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSambaModule
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,worker -sDYNAMIC_EXECUTION=0)

# The module web/wasm/<output>.js (and .wasm) of `sources` over the core library `core`, with
# `options` added to its compiling and linking.
function(add_samba_module target output sources core options link_options)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${core})
  target_compile_options(${target} PRIVATE ${SAMBA_WASM_COMPILE_OPTIONS} ${options})
  target_compile_options(${core} PRIVATE ${SAMBA_WASM_COMPILE_OPTIONS} ${options})
  target_link_options(${target} PRIVATE ${SAMBA_WASM_LINK_OPTIONS} ${options} ${link_options})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output}
    SUFFIX .js
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../web/wasm)
endfunction()

add_samba_module(samba_wasm samba-core bindings.cpp samba_core "" "")
add_samba_module(samba_bench_wasm samba-bench "bench_bindings.cpp;${CMAKE_CURRENT_SOURCE_DIR}/../samples/samples.cpp"
  samba_core "" "")

# The same module with threads (Emscripten pthreads): samba-core-threads.js and its .wasm and
# .worker.js. Its memory is a SharedArrayBuffer, which a page may use only when cross-origin isolated
# (build-scripts/serve.mjs sends the headers); web/solver/worker.js loads it there and samba-core.js
# elsewhere, with the same bits (parallel.h). The core is built again for it: code that shares its
# memory is compiled with atomics. PTHREAD_POOL_SIZE: the threads a solve may use besides its own,
# started with the module (parallel.h kMostWebThreads, SAMBA_MOST_WEB_THREADS here); STRICT=2: a
# thread asked beyond them fails instead of waiting for ever. Emscripten warns that a growing shared
# memory slows the JS that reads it: the bindings read and write it a few times a solve (the text
# in, the frames out).
set(SAMBA_MOST_WEB_THREADS 4)
add_samba_core(samba_core_threads)
target_compile_definitions(samba_core_threads PUBLIC SAMBA_MOST_WEB_THREADS=${SAMBA_MOST_WEB_THREADS})
add_samba_module(samba_wasm_threads samba-core-threads bindings.cpp samba_core_threads -pthread
  "-sMAXIMUM_MEMORY=2GB;-sPTHREAD_POOL_SIZE=Math.min(Math.max(navigator.hardwareConcurrency,1),${SAMBA_MOST_WEB_THREADS})-1;-sPTHREAD_POOL_SIZE_STRICT=2")
