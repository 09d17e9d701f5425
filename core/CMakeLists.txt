# core: the models (plant, road, sensor, controllers), the closed-loop
# simulator and its metrics, signal processing, configuration.
file(GLOB_RECURSE RAISC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(raisc_core STATIC ${RAISC_CORE_SOURCES})
target_include_directories(raisc_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/raisc>)
target_link_libraries(raisc_core PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX Boost::headers)
if(RAISC_MPI)  # only core/parallel/ranks.cpp includes mpi.h
  target_link_libraries(raisc_core PRIVATE MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/parallel/ranks.cpp PROPERTIES COMPILE_DEFINITIONS RAISC_WITH_MPI)
endif()
# The lane kernels: the only objects built with the lane flags (CMakeLists.txt):
# the closed loop, the road synthesis, each design's laws in every number
# type (core/control/*_lanes.cpp, law_controller.hpp) and the estimators in
# lanes (core/estimation/estimator_lanes.cpp): every core/*/*_lanes.cpp.
file(GLOB RAISC_LAW_LANE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_lanes.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/control/scalar_controller.cpp)
set(RAISC_CORE_LANE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/closed_loop.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/road/harmonic_synthesis.cpp ${RAISC_LAW_LANE_SOURCES})
set(RAISC_CORE_LANE_SOURCES ${RAISC_CORE_LANE_SOURCES} PARENT_SCOPE)
set_source_files_properties(${RAISC_CORE_LANE_SOURCES} PROPERTIES COMPILE_OPTIONS "${RAISC_LANE_FLAGS}")
# binary_identity() (core/io/run_environment.cpp) reads the executable's
# GNU build ID; link every raisc executable with one (a linker without the
# flag leaves the slower file hash as the identity).
include(CheckLinkerFlag)
check_linker_flag(CXX "-Wl,--build-id=sha1" RAISC_HAVE_BUILD_ID)
if(RAISC_HAVE_BUILD_ID)
  target_link_options(raisc_core PUBLIC $<BUILD_INTERFACE:-Wl,--build-id=sha1>)
endif()
if(RAISC_SANITIZE)  # a project linking a sanitized raisc needs the sanitizer runtime too
  target_link_options(raisc_core PUBLIC -fsanitize=${RAISC_SANITIZE})
endif()
# The version and commit reach one file only (build_info.cpp), through a
# header regenerated at every build, so a new commit rebuilds one object.
add_custom_target(raisc_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_info_generated.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/config/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info_generated.hpp
  COMMENT "raisc: recording the git commit")
add_dependencies(raisc_core raisc_build_info)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/config/build_info.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR}/generated
  OBJECT_DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info_generated.hpp)

if(RAISC_PYTHON)  # the Python package's copy (cmake/pic_copy.cmake)
  raisc_pic_copy(raisc_core)
endif()
