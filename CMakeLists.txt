cmake_minimum_required(VERSION 3.16)
project(toricut VERSION 0.1.0 LANGUAGES CXX)

# One tree, two builds:
#   native:     cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build
#   WebAssembly: npm run build   (emcmake cmake -S . -B build-wasm ...; see wasm/CMakeLists.txt)
# The core is one static library per pipeline stage (core/<stage>/*.cpp), so a
# stage and its tests build without the stages after it.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# The same floating-point results natively and in WebAssembly (docs/algorithm.md
# §14): Eigen's SSE packets sum in another order than its scalar code (which the
# WebAssembly build runs), and one ulp in a curvature can flip a tie between
# equal tunnels (the 2CylinderEngine's rows of identical holes).
add_compile_definitions(EIGEN_DONT_VECTORIZE)

option(TORICUT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(TORICUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EMSCRIPTEN)
  # Never put /usr/include on em++'s include path (it would pull the host's libc
  # headers): a build-local shim folder links just the header-only libraries.
  set(TORICUT_SHIM ${CMAKE_BINARY_DIR}/include-shim)
  file(MAKE_DIRECTORY ${TORICUT_SHIM})
  foreach(pair "Eigen=/usr/include/eigen3/Eigen" "boost=/usr/include/boost"
               "tiny_gltf.h=/usr/include/tiny_gltf.h" "nlohmann=/usr/include/nlohmann")
    string(REPLACE "=" ";" kv ${pair})
    list(GET kv 0 name)
    list(GET kv 1 target)
    if(NOT EXISTS ${TORICUT_SHIM}/${name})
      file(CREATE_LINK ${target} ${TORICUT_SHIM}/${name} SYMBOLIC)
    endif()
  endforeach()
  # C++ exceptions: "wasm" (native WebAssembly exception handling,
  # -fwasm-exceptions; Node >= 17, every current browser) or "js" (emscripten's
  # JS-based unwinding, for older runtimes, which routes every call that may
  # throw through a JS trampoline; docs/benchmark.md has the cost).
  set(TORICUT_WASM_EXCEPTIONS wasm CACHE STRING "wasm or js")
  set_property(CACHE TORICUT_WASM_EXCEPTIONS PROPERTY STRINGS wasm js)
  if(TORICUT_WASM_EXCEPTIONS STREQUAL "wasm")
    set(TORICUT_EH_FLAG -fwasm-exceptions)
  elseif(TORICUT_WASM_EXCEPTIONS STREQUAL "js")
    set(TORICUT_EH_FLAG -fexceptions)
  else()
    message(FATAL_ERROR "TORICUT_WASM_EXCEPTIONS is '${TORICUT_WASM_EXCEPTIONS}': use wasm or js")
  endif()
  add_compile_options(${TORICUT_EH_FLAG})
  add_link_options(${TORICUT_EH_FLAG})
  set(TORICUT_THIRD_PARTY_INCLUDES ${TORICUT_SHIM})
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Boost 1.74 REQUIRED)
  set(TORICUT_THIRD_PARTY_INCLUDES /usr/include/eigen3 ${Boost_INCLUDE_DIRS})
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
endif()

# toricut_stage(NAME DEPS...) builds core/NAME/*.cpp as library tc_NAME.
function(toricut_stage name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/${name}/*.cpp)
  if(srcs)
    add_library(tc_${name} STATIC ${srcs})
    set(scope PUBLIC)
  else()  # a stage with headers only (or not written yet)
    add_library(tc_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(tc_${name} ${scope} ${CMAKE_CURRENT_SOURCE_DIR}/core)
  target_include_directories(tc_${name} SYSTEM ${scope} ${TORICUT_THIRD_PARTY_INCLUDES})
  foreach(dep ${ARGN})
    target_link_libraries(tc_${name} ${scope} tc_${dep})
  endforeach()
endfunction()

# The pipeline, in order (see README "Architecture").
toricut_stage(mesh)
toricut_stage(io mesh)
# Compressed glTF in the native reader (core/io/gltf_compression.cpp, docs/robustness.md):
# KHR_draco_mesh_compression with Debian's libdraco-dev, EXT_meshopt_compression
# with libmeshoptimizer-dev (0.18: not KHR_meshopt_compression). The emscripten build
# leaves it to the page's three.js decoders and compiles without it.
if(NOT EMSCRIPTEN)
  option(TORICUT_NATIVE_COMPRESSED_GLTF "Decode Draco- and meshopt-compressed glTF natively (libdraco-dev, libmeshoptimizer-dev)" ON)
  if(TORICUT_NATIVE_COMPRESSED_GLTF)
    find_package(draco CONFIG)
    if(NOT draco_FOUND)
      message(FATAL_ERROR "libdraco-dev not found: run scripts/setup.sh, or configure with -DTORICUT_NATIVE_COMPRESSED_GLTF=OFF")
    endif()
    find_package(meshoptimizer CONFIG)
    if(NOT meshoptimizer_FOUND)
      message(FATAL_ERROR "libmeshoptimizer-dev not found: run scripts/setup.sh, or configure with -DTORICUT_NATIVE_COMPRESSED_GLTF=OFF")
    endif()
    target_link_libraries(tc_io PUBLIC draco::draco meshoptimizer::meshoptimizer)
    target_compile_definitions(tc_io PRIVATE TORICUT_HAVE_DRACO=1 TORICUT_HAVE_MESHOPT=1)
  endif()
endif()
toricut_stage(topology mesh io)
toricut_stage(generate mesh)
toricut_stage(curvature mesh)
toricut_stage(geodesics mesh)
toricut_stage(classify mesh)
toricut_stage(cut mesh)
toricut_stage(cycles mesh curvature classify topology)
toricut_stage(verify mesh)
toricut_stage(seeds mesh cycles cut topology)
toricut_stage(partition mesh cut topology)
toricut_stage(smooth mesh)
toricut_stage(decompose mesh topology curvature geodesics cycles classify cut seeds partition verify smooth)
toricut_stage(api mesh io topology generate decompose verify)

add_library(toricut_core INTERFACE)
target_link_libraries(toricut_core INTERFACE tc_api)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/cli/*.cpp)
  add_executable(toricut ${cli_srcs})
  target_link_libraries(toricut PRIVATE toricut_core)
  target_compile_definitions(toricut PRIVATE TORICUT_VERSION="${PROJECT_VERSION}")

  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests/native)
  endif()
endif()

option(TORICUT_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang; see scripts/fuzz.sh)" OFF)
if(TORICUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
