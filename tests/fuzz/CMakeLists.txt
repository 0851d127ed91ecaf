# libFuzzer harnesses (clang only): configure the whole tree with clang and
# -fsanitize=fuzzer-no-link,address,undefined so the libraries are
# instrumented, then these link with -fsanitize=fuzzer. scripts/fuzz.sh does it.
#   fuzz_read_<fmt>: toricut::readMesh on the bytes as "input.<fmt>"
#   fuzz_api:        toricut::infoJson + toricut::decomposeJson on inputs <= 4 KB
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TORICUT_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()

foreach(fmt obj gltf glb ply stl off)
  add_executable(fuzz_read_${fmt} read_fuzzer.cpp)
  target_compile_definitions(fuzz_read_${fmt} PRIVATE TORICUT_FUZZ_FILE_NAME="input.${fmt}")
  target_link_libraries(fuzz_read_${fmt} PRIVATE tc_io)
  target_link_options(fuzz_read_${fmt} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(fuzz_api api_fuzzer.cpp)
target_link_libraries(fuzz_api PRIVATE toricut_core)
target_link_options(fuzz_api PRIVATE -fsanitize=fuzzer)
