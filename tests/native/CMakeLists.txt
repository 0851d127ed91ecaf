# One GoogleTest executable per test file: tests/native/<stage>_<topic>_test.cpp
# links the library of <stage> (the text before the first underscore), so a
# stage's tests build without the stages after it.
find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes from Debian's libcgal-demo (fetched and cached by scripts/fetch-test-meshes.sh).
set(TORICUT_CGAL_MESHES "$ENV{TORICUT_CGAL_MESHES}" CACHE PATH "libcgal-demo data/meshes folder")
if(NOT TORICUT_CGAL_MESHES)
  set(TORICUT_CGAL_MESHES ${CMAKE_SOURCE_DIR}/.cache/cgal/data/meshes)
endif()

file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" stage ${name})
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/fixtures.cpp
                         ${CMAKE_CURRENT_SOURCE_DIR}/support/shapes.cpp
                         ${CMAKE_CURRENT_SOURCE_DIR}/support/part_count.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tc_${stage} tc_io tc_generate tc_topology tc_verify GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TORICUT_CGAL_MESHES="${TORICUT_CGAL_MESHES}"
    TORICUT_FIXTURES="${CMAKE_SOURCE_DIR}/tests/fixtures")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
