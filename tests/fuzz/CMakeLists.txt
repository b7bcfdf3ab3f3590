# The fuzz targets' entry points (fuzz/fuzz_*.cpp), each compiled with this build's compiler into
# its own executable with a driver that needs no libFuzzer (replay_main.cpp), and fed every kept
# fault (fuzz/regressions/TARGET/) and every committed seed (fuzz/corpus/TARGET/) once, in every
# ctest run. Each target defines LLVMFuzzerTestOneInput, hence one executable per target.
set(fuzz_libs_lint shadecheck_validator)
set(fuzz_libs_compile shadecheck_validator)
set(fuzz_libs_port shadecheck_validator)
set(fuzz_libs_scene shadecheck_scene)
set(fuzz_libs_mesh shadecheck_scene)
set(fuzz_libs_sources shadecheck_sources shadecheck_report)
set(fuzz_libs_texture shadecheck_scene)
foreach(target lint compile port scene mesh sources texture)
  set(source ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${target}.cpp)
  if(NOT EXISTS ${source})
    continue()
  endif()
  set(name fuzz_replay_${target})
  add_executable(${name} replay_main.cpp ${source})
  target_link_libraries(${name} PRIVATE ${fuzz_libs_${target}})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shadecheck_target_warnings(${name})
  set(inputs "")
  foreach(folder regressions corpus)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/fuzz/${folder}/${target})
      list(APPEND inputs ${PROJECT_SOURCE_DIR}/fuzz/${folder}/${target})
    endif()
  endforeach()
  add_test(NAME ${name} COMMAND ${name} ${inputs})
  set_tests_properties(${name} PROPERTIES LABELS fuzz-replay TIMEOUT 120)
endforeach()

# The structure-aware mutator the libFuzzer builds use, tested for what makes it worth having.
shadecheck_add_unit_test(fuzz_mutator_tests
  SOURCES glsl_mutator_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/glsl_mutator.cpp
  LIBS shadecheck_validator)
target_include_directories(fuzz_mutator_tests PRIVATE ${PROJECT_SOURCE_DIR})
