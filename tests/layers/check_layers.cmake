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
  studies/runner studies/cli                    # front ends
  python/src)                                   # the Python package's module (may run the CLI's subcommands)
# The machinery folders may include each other (one level).
set(RAISC_BASE core/config core/io core/random core/stats core/parallel core/simd)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers: give -DSOURCE_DIR=")
endif()
# The front ends reach optimize/ only through studies/workflow.
set(RAISC_FRONT_ENDS studies/runner studies/cli python/src)

# The layer of a tree path (a folder or a file): the longest listed folder
# that holds it (a nested folder such as optimize/algorithm/pagmo_module
# belongs to optimize/algorithm), or "" when no listed folder does.
function(layer_of path out)
  set(best "")
  foreach(l IN LISTS RAISC_LAYERS)
    string(LENGTH "${l}" n)
    string(LENGTH "${best}" nb)
    if((path STREQUAL l OR path MATCHES "^${l}/") AND n GREATER nb)
      set(best ${l})
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

set(violations "")
set(checked 0)
foreach(dir IN LISTS RAISC_LAYERS)
  list(FIND RAISC_LAYERS ${dir} rank)
  file(GLOB_RECURSE files ${SOURCE_DIR}/${dir}/*.hpp ${SOURCE_DIR}/${dir}/*.cpp)
  foreach(f IN LISTS files)
    file(RELATIVE_PATH frel ${SOURCE_DIR} ${f})
    layer_of(${frel} own)
    if(NOT own STREQUAL dir)  # a nested folder listed as its own layer: checked there
      continue()
    endif()
    get_filename_component(fdir ${frel} DIRECTORY)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${f} lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      # Every include form: "#include", "#  include", <...> and "...".
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
        continue()
      endif()
      set(inc ${CMAKE_MATCH_1})
      if(inc MATCHES "^(core|optimize|studies)/")
        set(target_path ${inc})
      elseif(EXISTS ${SOURCE_DIR}/${fdir}/${inc})  # relative to the including file
        get_filename_component(abs ${SOURCE_DIR}/${fdir}/${inc} ABSOLUTE)
        file(RELATIVE_PATH target_path ${SOURCE_DIR} ${abs})
        if(NOT target_path MATCHES "^(core|optimize|studies)/")
          list(APPEND violations "${frel}:${n}: includes ${inc}, outside core/, optimize/ and studies/")
          continue()
        endif()
        if(NOT target_path MATCHES "^${fdir}/[^/]+$")
          list(APPEND violations "${frel}:${n}: includes ${inc} relatively (name another folder's header from the tree root)")
        endif()
      else()
        continue()  # a system or library header
      endif()
      get_filename_component(tdir ${target_path} DIRECTORY)
      layer_of(${tdir} target)
      if(target STREQUAL "")
        list(APPEND violations "${frel}:${n}: includes ${inc}, a folder the layer list does not name")
        continue()
      endif()
      list(FIND RAISC_LAYERS ${target} trank)
      list(FIND RAISC_FRONT_ENDS ${dir} front)
      if(front GREATER -1 AND target MATCHES "^optimize/")
        list(APPEND violations "${frel}:${n}: the front end ${dir} includes ${inc}, not through studies/workflow")
      elseif(NOT target STREQUAL dir)
        list(FIND RAISC_BASE ${dir} dbase)
        list(FIND RAISC_BASE ${target} tbase)
        if(trank GREATER rank AND NOT (dbase GREATER -1 AND tbase GREATER -1))
          list(APPEND violations "${frel}:${n}: ${dir} includes ${target}, a layer above it")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
# Every source folder must have its place in the list (a nested folder
# belongs to the listed folder that holds it).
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
