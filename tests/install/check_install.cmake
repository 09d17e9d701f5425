# Installs the build into a scratch prefix, builds tests/install/consumer
# against it with find_package(raisc) and runs it. Run as
#   cmake -DBUILD_DIR=<build> -DSOURCE_DIR=<tree> -DWORK_DIR=<scratch> -DCXX_COMPILER=<c++>
#         [-DPYTHON=<python3> -DPYTHON_DIR=<lib/python3.X/dist-packages>] -P check_install.cmake
# With PYTHON, the installed Python package is imported from the prefix and
# runs a simulation.
# The consumer is built with the build's own C++ compiler: its OpenMP
# runtime is the library's (GCC's libgomp, clang's libomp).
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
file(GLOB module ${WORK_DIR}/prefix/lib*/raisc/libraisc_pagmo.so)
if(NOT module)
  message(FATAL_ERROR "not installed: the pagmo module lib*/raisc/libraisc_pagmo.so")
endif()
foreach(f bin/raisc include/raisc/core/scenario/run_scenario.hpp lib/cmake/raisc/raiscConfig.cmake)
  if(NOT EXISTS ${WORK_DIR}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/consumer/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed: ${out}")
endif()
message(STATUS "installed raisc used by a consumer project: ${out}")
if(PYTHON)
  if(NOT EXISTS ${WORK_DIR}/prefix/${PYTHON_DIR}/raisc/__init__.py)
    message(FATAL_ERROR "not installed: the Python package ${PYTHON_DIR}/raisc")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_DIR}
                          ${PYTHON} -c "import raisc, os; r = raisc.simulate(set={'simulation.duration': 2.0}); print(os.path.dirname(raisc.__file__), r.status)"
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${WORK_DIR}/prefix/.* ok")
    message(FATAL_ERROR "the installed Python package failed: ${out}${err}")
  endif()
  message(STATUS "installed Python package: ${out}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
