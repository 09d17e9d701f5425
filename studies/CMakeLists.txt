# studies: the `raisc` command line (subcommands) and the study runner.
file(GLOB_RECURSE RAISC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(raisc ${RAISC_CLI_SOURCES})
target_link_libraries(raisc PRIVATE raisc_optimize raisc_core CLI11::CLI11)
set_target_properties(raisc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(raisc PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
