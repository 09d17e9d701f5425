# raisc_pic_copy(TARGET): TARGET_pic, the same static library built as
# position-independent code, for the Python package's shared module
# (python/). The executable and the other libraries keep the PIE code they
# had: -fPIC measured 3-11 % slower on scalar runs and 1-3 % on lanes
# (docs/python.md). Called in the directory that made TARGET, so that the
# per-source properties there (the lane flags, MPI, the pagmo module's
# paths) apply to the copy too.
function(raisc_pic_copy t)
  get_target_property(sources ${t} SOURCES)
  add_library(${t}_pic STATIC EXCLUDE_FROM_ALL ${sources})
  foreach(p INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS INTERFACE_INCLUDE_DIRECTORIES
            INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS INTERFACE_LINK_OPTIONS)
    get_target_property(v ${t} ${p})
    if(v)
      set_property(TARGET ${t}_pic PROPERTY ${p} "${v}")
    endif()
  endforeach()
  foreach(p LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(v ${t} ${p})
    if(v)
      list(TRANSFORM v REPLACE "^(raisc_core|raisc_optimize|raisc_studies|raisc_cli)$" "\\1_pic")
      set_property(TARGET ${t}_pic PROPERTY ${p} "${v}")
    endif()
  endforeach()
  get_target_property(deps ${t} MANUALLY_ADDED_DEPENDENCIES)
  if(deps)
    add_dependencies(${t}_pic ${deps})
  endif()
  set_target_properties(${t}_pic PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${t}_pic PRIVATE -fno-semantic-interposition)
endfunction()
