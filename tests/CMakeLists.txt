# One Catch2 test file per unit, each its own executable, registered with
# CTest through Catch.cmake. Benchmarks live in bench/ and are not tests.
include(Catch)
file(GLOB RAISC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_library(raisc_test_main OBJECT test_main.cpp)
target_link_libraries(raisc_test_main PUBLIC Catch2::Catch2)
# The loaders' fuzz targets (tests/fuzz): the seeded driver in the tests and,
# with -DRAISC_FUZZ=ON and clang, one libFuzzer executable per target.
add_library(raisc_fuzz_targets STATIC fuzz/fuzz_targets.cpp)
target_link_libraries(raisc_fuzz_targets PUBLIC raisc_studies raisc_optimize raisc_core)
foreach(src ${RAISC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  # A ';' in a test name splits it into CTest entries that run nothing and
  # pass (CMake lists): refuse such names at configure time.
  file(STRINGS ${src} bad_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(bad_names)
    message(FATAL_ERROR "${src}: a TEST_CASE name contains ';', which CTest would split: ${bad_names}")
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE raisc_test_main raisc_fuzz_targets raisc_studies raisc_optimize raisc_core Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE
    RAISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAISC_BINARY="$<TARGET_FILE:raisc>")
  add_dependencies(${name} raisc)
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endforeach()

# The lane simulator's test instantiates the lane kernels itself: the lane flags.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lane_simulator_test.cpp PROPERTIES COMPILE_OPTIONS "${RAISC_LANE_FLAGS}")

option(RAISC_FUZZ "build the libFuzzer executables (clang only; scripts/fuzz.sh)" OFF)
if(RAISC_FUZZ)
  set(RAISC_FUZZ_TARGETS config study controller_database classifier_model numeric_csv bench_csv bench_design)
  list(LENGTH RAISC_FUZZ_TARGETS n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    list(GET RAISC_FUZZ_TARGETS ${i} t)
    add_executable(fuzz_${t} fuzz/libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE RAISC_FUZZ_TARGET=${i})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE raisc_fuzz_targets)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()

add_subdirectory(bench)

# scripts/fuzz.sh builds the library with clang: the lane kernels, whose
# GCC vector idioms clang refuses most readily (a reference to a vector's
# element), must stay clang-clean. A syntax check with this build's lane
# flags; skipped, and says so, where clang++ is not installed.
find_program(RAISC_CLANGXX NAMES clang++ clang++-14)
set(RAISC_LANE_SOURCES ${RAISC_CORE_LANE_SOURCES}
                       ${CMAKE_CURRENT_SOURCE_DIR}/lane_simulator_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_lanes.cpp)
if(RAISC_CLANGXX)
  get_target_property(RAISC_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_test(NAME clang_lane_kernels
           COMMAND ${CMAKE_COMMAND} -DCLANGXX=${RAISC_CLANGXX} "-DFLAGS=${RAISC_LANE_FLAGS}" "-DSOURCES=${RAISC_LANE_SOURCES}"
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLANES=${RAISC_LANES} -DGROUP_VECTORS=${RAISC_GROUP_VECTORS}
                   "-DEIGEN_INCLUDE=${RAISC_EIGEN_INCLUDE}" -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_clang.cmake)
else()
  add_test(NAME clang_lane_kernels COMMAND ${CMAKE_COMMAND} -E echo "skipped: clang++ not found (scripts/setup.sh installs it)")
  set_tests_properties(clang_lane_kernels PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# Every include points down the layers (docs/architecture.md).
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)

# The Python package (python/, docs/python.md): its pytest suite over this
# build's package and binary. Built without pybind11, it says why it is skipped.
if(RAISC_PYTHON)
  add_test(NAME python_package COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)  # -rs: every skip with its reason
  set_tests_properties(python_package PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RAISC_BINARY=$<TARGET_FILE:raisc>;RAISC_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
else()
  add_test(NAME python_package COMMAND ${CMAKE_COMMAND} -E echo
           "skipped: this build was configured without the Python package (pybind11-dev, python3-dev, python3-numpy, python3-pytest: scripts/setup.sh installs them; then reconfigure)")
  set_tests_properties(python_package PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()

# cmake --install and find_package(raisc) from another project.
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                       -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                                       "-DPYTHON=$<$<BOOL:${RAISC_PYTHON}>:${Python_EXECUTABLE}>" "-DPYTHON_DIR=${RAISC_PYTHON_INSTALL_DIR}"
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# MPI (docs/scaling.md): the task pool on 1-3 ranks and whole runs against
# the single-process files. Built without MPI, they are skipped and say why.
if(RAISC_MPI)
  set(RAISC_MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  if(RAISC_SANITIZE)
    # Open MPI keeps memory until exit in components it has dlclose'd by
    # then, so LeakSanitizer cannot even name them (open-mpi/ompi#12584):
    # these tests check memory errors and undefined behaviour, not leaks;
    # raisc's own code is leak-checked by every single-process test.
    list(APPEND RAISC_MPI_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1")
  endif()
  add_executable(task_pool_check mpi/task_pool_check.cpp)
  target_link_libraries(task_pool_check PRIVATE raisc_core)
  foreach(n 1 2 3)
    add_test(NAME mpi_task_pool_${n}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe $<TARGET_FILE:task_pool_check>)
    set_tests_properties(mpi_task_pool_${n}_ranks PROPERTIES ENVIRONMENT "${RAISC_MPI_TEST_ENV}")
  endforeach()
  # Each mode runs raisc several times on up to 3 ranks (10 s in a release
  # build on 2 cores); under the sanitizers a run is many times slower
  # (mpi_study and mpi_resume took more than 300 s there), so they get longer.
  if(RAISC_SANITIZE)
    set(RAISC_MPI_TEST_TIMEOUT 1800)
  else()
    set(RAISC_MPI_TEST_TIMEOUT 300)
  endif()
  foreach(mode study tune pareto resume more-ranks bad-input math-library)
    add_test(NAME mpi_${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi.sh $<TARGET_FILE:raisc> ${MPIEXEC_EXECUTABLE}
                                      ${CMAKE_CURRENT_BINARY_DIR}/mpi_${mode} ${mode})
    set_tests_properties(mpi_${mode} PROPERTIES TIMEOUT ${RAISC_MPI_TEST_TIMEOUT} ENVIRONMENT "${RAISC_MPI_TEST_ENV}"
                                                SKIP_REGULAR_EXPRESSION "skipped: ")
  endforeach()
else()
  foreach(t task_pool study tune pareto resume more-ranks bad-input math-library)
    add_test(NAME mpi_${t} COMMAND ${CMAKE_COMMAND} -E echo "skipped: this build was configured without MPI (install libopenmpi-dev openmpi-bin, or scripts/setup.sh, and reconfigure)")
    set_tests_properties(mpi_${t} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  endforeach()
  # A launcher starting several copies of a build without MPI: exit 2 and why.
  add_test(NAME mpi_launch_without_mpi
           COMMAND sh -c "out=$(OMPI_COMM_WORLD_SIZE=2 \"$0\" limits 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && echo \"$out\" | grep -q 'built without MPI'"
                   $<TARGET_FILE:raisc>)
endif()
