# core: the models (plant, road, sensor, controllers), the closed-loop
# simulator and its metrics, signal processing, configuration.
file(GLOB_RECURSE RAISC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(raisc_core STATIC ${RAISC_CORE_SOURCES})
target_include_directories(raisc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raisc_core PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX)
# The version and commit reach one file only, so a new commit rebuilds one
# object, not the library.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/config/build_info.cpp PROPERTIES
  COMPILE_DEFINITIONS "RAISC_VERSION=\"${PROJECT_VERSION}\";RAISC_GIT_COMMIT=\"${RAISC_GIT_COMMIT}\"")
