# studies: the study engine (YAML studies: stages, sweeps, journals) and the
# `raisc` command line (subcommands).
file(GLOB_RECURSE RAISC_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/workflow/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp)
add_library(raisc_studies STATIC ${RAISC_RUNNER_SOURCES})
target_link_libraries(raisc_studies PUBLIC raisc_optimize raisc_core nlohmann_json::nlohmann_json)
target_compile_definitions(raisc_studies PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(RAISC_PYTHON)  # where the report workflow finds the interpreter and the package (docs/report.md)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/workflow/report_workflow.cpp PROPERTIES COMPILE_DEFINITIONS
    "RAISC_PYTHON_EXECUTABLE=\"${Python_EXECUTABLE}\";RAISC_PYTHON_PACKAGE_BUILT=\"${PROJECT_BINARY_DIR}/python\";RAISC_PYTHON_PACKAGE_INSTALLED=\"${CMAKE_INSTALL_PREFIX}/${RAISC_PYTHON_INSTALL_DIR}\"")
endif()

# The subcommands as a library (the executable's main() and the Python
# package, python/, which runs the file-writing workflows through them).
file(GLOB_RECURSE RAISC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER RAISC_CLI_SOURCES EXCLUDE REGEX "/cli/main\\.cpp$")
add_library(raisc_cli STATIC ${RAISC_CLI_SOURCES})
target_link_libraries(raisc_cli PUBLIC raisc_studies raisc_optimize raisc_core CLI11::CLI11)
target_compile_definitions(raisc_cli PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(raisc ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(raisc PRIVATE raisc_cli)
set_target_properties(raisc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(raisc PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(RAISC_PYTHON)  # the Python package's copies (cmake/pic_copy.cmake)
  raisc_pic_copy(raisc_studies)
  raisc_pic_copy(raisc_cli)
endif()
