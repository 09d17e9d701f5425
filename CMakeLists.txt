cmake_minimum_required(VERSION 3.20)
project(raisc VERSION 0.1.0 LANGUAGES CXX)

# raisc: road-adaptive active suspension design studies.
# Dependencies come from Debian packages only (see scripts/setup.sh).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra)
# GCC 12's -Wrestrict misfires inside std::string concatenation (GCC bug
# 105329, fixed in 13); it is silenced for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# Results must not depend on the compiler's freedom to contract a*b+c: keep
# IEEE semantics (no -ffast-math, no FMA contraction) so that one thread or
# many, this build or the next, give identical files.
add_compile_options(-ffp-contract=off)

# Sanitizer builds (docs/hardening.md, scripts/sanitize.sh):
#   cmake -B build-asan -DRAISC_SANITIZE=address,undefined
set(RAISC_SANITIZE "" CACHE STRING "comma-separated -fsanitize= list (e.g. address,undefined); empty: none")
if(RAISC_SANITIZE)
  add_compile_options(-fsanitize=${RAISC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RAISC_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(Boost 1.74 REQUIRED)            # header-only: Boost.Math (Student t quantiles), Boost.Random (the sensors' ziggurat normal)
find_package(nlohmann_json 3 REQUIRED)       # provenance sidecars
find_package(pagmo REQUIRED)                 # 2.18 (Debian 12): NSGA-II, non-dominated sorting, hypervolume (Pareto fronts)
# Open MPI (Debian libopenmpi-dev, openmpi-bin) is optional: with it,
# `mpirun -n R raisc run|tune` spreads the work over R ranks (docs/scaling.md);
# without it (or with -DRAISC_WITH_MPI=OFF) everything works on one process.
option(RAISC_WITH_MPI "use MPI when it is found" ON)
set(RAISC_MPI OFF)
if(RAISC_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RAISC_MPI ON)
  endif()
endif()
message(STATUS "raisc: MPI ${RAISC_MPI}")

# The lane kernels (core/simd/lanes.hpp, issue 18): RAISC_LANES doubles per
# vector. With RAISC_SIMD (default ON) the lane translation units (the lane
# simulator, its test and benchmark) are built for what this machine runs:
# -mavx512f and 8 lanes, or -mavx2 and 4 (one register per vector);
# without either (or with RAISC_SIMD off) auto is 2 lanes, SSE2's own
# registers, which measured 2.2x faster than 4 lanes on SSE2 halves
# (docs/tuning.md). A width set by hand wider than the registers runs on
# halves. The rest of the build keeps the baseline
# instruction set (Ceres and Eigen's alignment must match the Debian
# libraries). Results do not depend on either choice (IEEE operations,
# -ffp-contract=off).
set(RAISC_LANES auto CACHE STRING "doubles per lane vector: 2, 4, 8, or auto (8 with AVX-512F, 4 with AVX2, else 2)")
option(RAISC_SIMD "build the lane kernels for AVX2 / AVX-512F when this machine has it" ON)
# A lane translation unit that includes Eigen (a test, a benchmark) keeps the
# rest of the build's Eigen alignment, so Eigen types have one layout.
set(RAISC_LANE_FLAGS -fno-math-errno -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MAX_STATIC_ALIGN_BYTES=16)
if(RAISC_SIMD)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }"
                        RAISC_HAVE_AVX2)
  set(CMAKE_REQUIRED_FLAGS -mavx512f)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }"
                        RAISC_HAVE_AVX512F)
  unset(CMAKE_REQUIRED_FLAGS)
  if(RAISC_LANES STREQUAL "auto")
    set(RAISC_LANES 2)
    if(RAISC_HAVE_AVX512F)
      set(RAISC_LANES 8)
    elseif(RAISC_HAVE_AVX2)
      set(RAISC_LANES 4)
    endif()
  endif()
  if(RAISC_LANES EQUAL 8 AND RAISC_HAVE_AVX512F)  # one 512-bit register per vector
    list(APPEND RAISC_LANE_FLAGS -mavx512f -mfma)  # Eigen refuses AVX-512 without FMA; -ffp-contract=off keeps a*b+c unfused
  elseif(RAISC_HAVE_AVX2)
    list(APPEND RAISC_LANE_FLAGS -mavx2)
  endif()
endif()
if(RAISC_LANES STREQUAL "auto")  # RAISC_SIMD off: the portable width, SSE2's registers
  set(RAISC_LANES 2)
elseif(NOT RAISC_LANES MATCHES "^[248]$")
  message(FATAL_ERROR "RAISC_LANES = ${RAISC_LANES}: must be 2, 4, 8 or auto")
endif()
# The vectors of the widest lane group (core/simd/lanes.hpp, kGroupVectors):
# auto is three with 4 lanes a vector (AVX2's registers or SSE2's halves)
# and with 2 (SSE2's registers), each measured as fast a lane as two or
# faster (docs/tuning.md); two with AVX-512's 8 lanes (not measured with three).
# Results do not depend on it.
set(RAISC_GROUP_VECTORS auto CACHE STRING "vectors in the widest lane group: 2, 3, or auto")
if(RAISC_GROUP_VECTORS STREQUAL "auto")
  set(RAISC_GROUP_VECTORS 3)
  if(RAISC_LANES EQUAL 8)
    set(RAISC_GROUP_VECTORS 2)
  endif()
elseif(NOT RAISC_GROUP_VECTORS MATCHES "^[23]$")
  message(FATAL_ERROR "RAISC_GROUP_VECTORS = ${RAISC_GROUP_VECTORS}: must be 2, 3 or auto")
endif()
add_compile_definitions(RAISC_LANES=${RAISC_LANES} RAISC_GROUP_VECTORS=${RAISC_GROUP_VECTORS})
message(STATUS "raisc: ${RAISC_LANES} lanes, groups of ${RAISC_GROUP_VECTORS} vectors, lane flags ${RAISC_LANE_FLAGS}")

# The version and the git commit recorded in every result's provenance are
# read at each build (core/config/build_info.cmake).

include(GNUInstallDirs)  # before optimize/: the pagmo module's install path

# The Python package (python/, docs/python.md), with Debian's pybind11-dev
# and python3-dev for /usr/bin/python3 (Debian's numpy and scipy). Without
# pybind11 (or with -DRAISC_WITH_PYTHON=OFF) the rest builds as before and
# the Python tests say they were skipped. The package is a shared module
# over position-independent copies of the static libraries
# (cmake/pic_copy.cmake), built only for it.
option(RAISC_WITH_PYTHON "build the Python package when pybind11 is found" ON)
set(RAISC_PYTHON OFF)
if(RAISC_WITH_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, whose numpy the package uses (not a pyenv on PATH)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
    if(pybind11_FOUND)
      set(RAISC_PYTHON ON)
    endif()
  endif()
endif()
message(STATUS "raisc: Python package ${RAISC_PYTHON}")
if(RAISC_PYTHON)
  # cmake --install: the package where Debian's python3 finds it (prefix
  # /usr: lib/python3/dist-packages; any other prefix, /usr/local by
  # default: lib/python3.X/dist-packages, on Debian's sys.path for /usr/local).
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(raisc_py_default lib/python3/dist-packages)
  else()
    set(raisc_py_default lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
  set(RAISC_PYTHON_INSTALL_DIR ${raisc_py_default} CACHE STRING "where cmake --install puts the Python package (relative to the prefix)")
endif()
include(cmake/pic_copy.cmake)

add_subdirectory(core)
add_subdirectory(optimize)
add_subdirectory(studies)
if(RAISC_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install: the raisc binary, the libraries, the headers under
# include/raisc/ (core/, optimize/, studies/ as in the tree) and
# lib/cmake/raisc/raiscConfig.cmake, so that another project says
#   find_package(raisc REQUIRED)
#   target_link_libraries(app PRIVATE raisc::raisc_studies)
# (tests/install checks this on every run of the suite).
include(CMakePackageConfigHelpers)
install(TARGETS raisc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS raisc_pagmo LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/raisc)
install(TARGETS raisc_core raisc_optimize raisc_studies EXPORT raiscTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core optimize studies DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/raisc
        FILES_MATCHING PATTERN "*.hpp" PATTERN "examples" EXCLUDE PATTERN "gains" EXCLUDE PATTERN "reference" EXCLUDE)
install(EXPORT raiscTargets NAMESPACE raisc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raisc)
configure_package_config_file(cmake/raiscConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/raiscConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raisc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/raiscConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/raiscConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/raiscConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raisc)

enable_testing()
add_subdirectory(tests)
