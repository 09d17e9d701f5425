# optimize: tuning problems, PSO, NLopt wrappers, the parallel batch
# evaluator and Ceres fitting.
file(GLOB_RECURSE RAISC_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(RAISC_OPTIMIZE_SOURCES)
  add_library(raisc_optimize STATIC ${RAISC_OPTIMIZE_SOURCES})
  target_link_libraries(raisc_optimize PUBLIC raisc_core NLopt::nlopt Ceres::ceres OpenMP::OpenMP_CXX)
  target_link_libraries(raisc_optimize PRIVATE Pagmo::pagmo)
else()
  add_library(raisc_optimize INTERFACE)
  target_link_libraries(raisc_optimize INTERFACE raisc_core)
endif()
