# clang++ -fsyntax-only on each of SOURCES with the lane flags FLAGS
# (tests/CMakeLists.txt, clang_lane_kernels); fails on the first error.
set(flags ${FLAGS})  # a CMake list
set(eigen)
foreach(d ${EIGEN_INCLUDE})
  list(APPEND eigen -isystem ${d})
endforeach()
foreach(src ${SOURCES})
  execute_process(
    COMMAND ${CLANGXX} -std=c++20 -fsyntax-only -fopenmp ${flags} -DRAISC_LANES=${LANES} -DRAISC_GROUP_VECTORS=${GROUP_VECTORS}
            "-DRAISC_SOURCE_DIR=\"${SOURCE_DIR}\"" "-DRAISC_BINARY=\"raisc\"" -I${SOURCE_DIR} ${eigen} ${src}
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "clang++ refuses ${src}:\n${err}")
  endif()
  message(STATUS "clang++ accepts ${src}")
endforeach()
