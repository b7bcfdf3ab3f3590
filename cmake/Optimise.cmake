# shadecheck_optimise_hot(target [SOURCES files...]): -O3 for code that is the check's per-pixel
# hot loop, in the optimised build types only (Debug stays as it is). It comes after the build
# type's -O2 on the command line, so it wins. With SOURCES, only those files of the target: at
# -O3, GCC 12 warns falsely (-Wrestrict, GCC bug 105651) in some std::string code elsewhere.
function(shadecheck_optimise_hot target)
  cmake_parse_arguments(HOT "" "" "SOURCES" ${ARGN})
  set(flag $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
  if(HOT_SOURCES)
    set_source_files_properties(${HOT_SOURCES} TARGET_DIRECTORY ${target} PROPERTIES COMPILE_OPTIONS "${flag}")
  else()
    target_compile_options(${target} PRIVATE ${flag})
  endif()
endfunction()
