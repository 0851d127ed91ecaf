# The WebAssembly module (only under emcmake; the top CMakeLists adds this folder
# when EMSCRIPTEN): one thin embind file over core/api and core/generate.
#   emcmake cmake -S . -B build-wasm -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-wasm --target toricut_wasm
# Output: build-wasm/wasm/toricut_core.js + toricut_core.wasm, an ES module whose
# default export is the factory createToricutCore(moduleOverrides) -> Promise.

add_executable(toricut_wasm binding.cpp)
set_target_properties(toricut_wasm PROPERTIES OUTPUT_NAME toricut_core SUFFIX ".js")
target_link_libraries(toricut_wasm PRIVATE toricut_core tc_generate)
target_compile_definitions(toricut_wasm PRIVATE TORICUT_VERSION="${PROJECT_VERSION}")

target_link_options(toricut_wasm PRIVATE
  --bind
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  # Not "node": with EXPORT_ES6 the node branch uses __dirname and breaks under
  # Node's ESM loader. Node users pass {wasmBinary} (tests/node/load.mjs).
  -sENVIRONMENT=web,worker
  -sEXPORT_NAME=createToricutCore
  -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=4GB
  # The heap never shrinks: grow it by 5 % of its size at a time, not 20 %, so
  # it ends near the run's peak (docs/benchmark.md "Memory").
  -sMEMORY_GROWTH_GEOMETRIC_STEP=0.05
  -sDYNAMIC_EXECUTION=0        # no eval / new Function: the page runs under a strict CSP
  -sFILESYSTEM=0
  $<$<CONFIG:Release>:-O3>)
