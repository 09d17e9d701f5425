# studies: the study engine (YAML studies: stages, sweeps, journals) and the
# `raisc` command line (subcommands).
file(GLOB_RECURSE RAISC_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/workflow/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp)
add_library(raisc_studies STATIC ${RAISC_RUNNER_SOURCES})
target_link_libraries(raisc_studies PUBLIC raisc_optimize raisc_core nlohmann_json::nlohmann_json)
target_compile_definitions(raisc_studies PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB_RECURSE RAISC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(raisc ${RAISC_CLI_SOURCES})
target_link_libraries(raisc PRIVATE raisc_studies raisc_optimize raisc_core CLI11::CLI11)
set_target_properties(raisc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(raisc PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
