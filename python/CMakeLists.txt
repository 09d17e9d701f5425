# The Python package `raisc` (docs/python.md): the extension module _raisc
# (python/src, pybind11 over the same libraries as the raisc executable) and
# the package's Python files (python/raisc), laid out in build/python/raisc
# so that PYTHONPATH=build/python /usr/bin/python3 -c "import raisc" works.
file(GLOB RAISC_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_raisc NO_EXTRAS ${RAISC_PY_SOURCES})
target_include_directories(_raisc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_raisc PRIVATE raisc_cli_pic)  # position-independent copies (cmake/pic_copy.cmake)
target_compile_definitions(_raisc PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(RAISC_PY_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/raisc)
set_target_properties(_raisc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAISC_PY_PACKAGE_DIR})

file(GLOB RAISC_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raisc/*.py)
add_custom_target(raisc_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RAISC_PY_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${RAISC_PY_FILES} ${RAISC_PY_PACKAGE_DIR}
  COMMENT "raisc: the Python package's files into ${RAISC_PY_PACKAGE_DIR}")

# cmake --install: RAISC_PYTHON_INSTALL_DIR (CMakeLists.txt).
install(TARGETS _raisc LIBRARY DESTINATION ${RAISC_PYTHON_INSTALL_DIR}/raisc)
install(FILES ${RAISC_PY_FILES} DESTINATION ${RAISC_PYTHON_INSTALL_DIR}/raisc)
