# One Catch2 test file per unit, each its own executable, registered with
# CTest through Catch.cmake. Benchmarks live in bench/ and are not tests.
include(Catch)
file(GLOB RAISC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_library(raisc_test_main OBJECT test_main.cpp)
target_link_libraries(raisc_test_main PUBLIC Catch2::Catch2)
foreach(src ${RAISC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  # A ';' in a test name splits it into CTest entries that run nothing and
  # pass (CMake lists): refuse such names at configure time.
  file(STRINGS ${src} bad_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(bad_names)
    message(FATAL_ERROR "${src}: a TEST_CASE name contains ';', which CTest would split: ${bad_names}")
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE raisc_test_main raisc_studies raisc_optimize raisc_core Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE
    RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAISC_BINARY="$<TARGET_FILE:raisc>")
  add_dependencies(${name} raisc)
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endforeach()

add_subdirectory(bench)
