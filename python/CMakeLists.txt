# The Python package `raisc` (docs/python.md): the extension module _raisc
# (python/src, pybind11 over the same libraries as the raisc executable) and
# the package's Python files (python/raisc), laid out in build/python/raisc
# so that PYTHONPATH=build/python /usr/bin/python3 -c "import raisc" works.
file(GLOB RAISC_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_raisc NO_EXTRAS ${RAISC_PY_SOURCES})
target_include_directories(_raisc PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_raisc PRIVATE raisc_cli)
target_compile_definitions(_raisc PRIVATE RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(RAISC_PY_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/raisc)
set_target_properties(_raisc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAISC_PY_PACKAGE_DIR})

file(GLOB RAISC_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raisc/*.py)
add_custom_target(raisc_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RAISC_PY_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${RAISC_PY_FILES} ${RAISC_PY_PACKAGE_DIR}
  COMMENT "raisc: the Python package's files into ${RAISC_PY_PACKAGE_DIR}")

# cmake --install: the package where Debian's python3 finds it (prefix /usr:
# lib/python3/dist-packages; any other prefix, /usr/local by default:
# lib/python3.X/dist-packages, on Debian's sys.path for /usr/local).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(raisc_py_default lib/python3/dist-packages)
else()
  set(raisc_py_default lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(RAISC_PYTHON_INSTALL_DIR ${raisc_py_default} CACHE STRING "where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS _raisc LIBRARY DESTINATION ${RAISC_PYTHON_INSTALL_DIR}/raisc)
install(FILES ${RAISC_PY_FILES} DESTINATION ${RAISC_PYTHON_INSTALL_DIR}/raisc)
