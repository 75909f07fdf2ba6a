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
