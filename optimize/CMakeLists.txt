# optimize: tuning problems, PSO, NLopt wrappers, the parallel batch
# evaluator and Ceres fitting.
file(GLOB_RECURSE RAISC_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER RAISC_OPTIMIZE_SOURCES EXCLUDE REGEX "/pagmo_module/")
# pagmo2 is not linked into the libraries: its calls live in a module loaded
# on first use (algorithm/pagmo_calls.hpp says why), built here, installed
# under <libdir>/raisc/ and found beside the executable, relative to it, at
# the configured prefix or in this build tree.
add_library(raisc_pagmo MODULE ${CMAKE_CURRENT_SOURCE_DIR}/algorithm/pagmo_module/pagmo_module.cpp)
target_include_directories(raisc_pagmo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(raisc_pagmo PRIVATE Pagmo::pagmo)
set_target_properties(raisc_pagmo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
set(RAISC_PAGMO_MODULE_NAME ${CMAKE_SHARED_MODULE_PREFIX}raisc_pagmo${CMAKE_SHARED_MODULE_SUFFIX})
if(RAISC_OPTIMIZE_SOURCES)
  add_library(raisc_optimize STATIC ${RAISC_OPTIMIZE_SOURCES})
  target_link_libraries(raisc_optimize PUBLIC raisc_core NLopt::nlopt Ceres::ceres OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
  add_dependencies(raisc_optimize raisc_pagmo)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/algorithm/pagmo_calls.cpp PROPERTIES COMPILE_DEFINITIONS
    "RAISC_PAGMO_MODULE_NAME=\"${RAISC_PAGMO_MODULE_NAME}\";RAISC_PAGMO_MODULE_RELDIR=\"${CMAKE_INSTALL_LIBDIR}/raisc\";RAISC_PAGMO_MODULE_INSTALLED=\"${CMAKE_INSTALL_FULL_LIBDIR}/raisc/${RAISC_PAGMO_MODULE_NAME}\";RAISC_PAGMO_MODULE_BUILT=\"${PROJECT_BINARY_DIR}/${RAISC_PAGMO_MODULE_NAME}\"")
else()
  add_library(raisc_optimize INTERFACE)
  target_link_libraries(raisc_optimize INTERFACE raisc_core)
endif()

if(RAISC_PYTHON AND RAISC_OPTIMIZE_SOURCES)  # the Python package's copy (cmake/pic_copy.cmake)
  raisc_pic_copy(raisc_optimize)
endif()
