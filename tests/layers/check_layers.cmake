# The layering check (docs/architecture.md): every #include of a raisc
# header points down the layers, or stays in its own folder. Run as
#   cmake -DSOURCE_DIR=<tree> -P tests/layers/check_layers.cmake
# It fails, listing each upward include as file:line, when one exists.
#
# The layers, bottom first. One home: docs/architecture.md lists the same
# order in words, and tests/CMakeLists.txt runs this as the test "layers".
set(RAISC_LAYERS
  core/config core/io core/random core/stats core/parallel core/simd  # machinery: no domain includes
  core/signal
  core/road core/model core/sensor core/estimation core/classify core/control  # the domain
  core/scenario                                 # one closed-loop run: config, plant + controller, metrics
  optimize/problem optimize/evaluation optimize/algorithm                      # design machinery
  optimize/fitting optimize/classifier optimize/tuning optimize/pareto         # design
  studies/workflow                              # workflows: typed options, run, one writer
  studies/runner studies/cli)                   # front ends
# The machinery folders may include each other (one level).
set(RAISC_BASE core/config core/io core/random core/stats core/parallel core/simd)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers: give -DSOURCE_DIR=")
endif()
set(violations "")
set(checked 0)
foreach(dir IN LISTS RAISC_LAYERS)
  list(FIND RAISC_LAYERS ${dir} rank)
  file(GLOB files ${SOURCE_DIR}/${dir}/*.hpp ${SOURCE_DIR}/${dir}/*.cpp)
  foreach(f IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${f} lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "^#include \"((core|optimize|studies)/[a-z_]+)/")
        set(target ${CMAKE_MATCH_1})
        list(FIND RAISC_LAYERS ${target} trank)
        if(trank EQUAL -1)
          list(APPEND violations "${f}:${n}: includes ${target}, a folder the layer list does not name")
        elseif(NOT target STREQUAL dir)
          list(FIND RAISC_BASE ${dir} dbase)
          list(FIND RAISC_BASE ${target} tbase)
          if(trank GREATER rank AND NOT (dbase GREATER -1 AND tbase GREATER -1))
            list(APPEND violations "${f}:${n}: ${dir} includes ${target}, a layer above it")
          endif()
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
# Every source folder must have its place in the list.
foreach(top core optimize studies)
  file(GLOB subs LIST_DIRECTORIES true ${SOURCE_DIR}/${top}/*)
  foreach(s IN LISTS subs)
    if(IS_DIRECTORY ${s})
      file(RELATIVE_PATH rel ${SOURCE_DIR} ${s})
      file(GLOB code ${s}/*.cpp ${s}/*.hpp)
      list(FIND RAISC_LAYERS ${rel} r)
      if(code AND r EQUAL -1)
        list(APPEND violations "${rel}: a source folder without a layer (add it to RAISC_LAYERS and docs/architecture.md)")
      endif()
    endif()
  endforeach()
endforeach()
if(violations)
  list(LENGTH violations nv)
  string(REPLACE ";" "\n  " text "${violations}")
  message(FATAL_ERROR "check_layers: ${nv} upward include(s):\n  ${text}")
endif()
message(STATUS "check_layers: ${checked} files, every include points down")
