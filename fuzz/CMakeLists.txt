# libFuzzer targets (docs/fuzzing.md), built when SHADECHECK_FUZZ=ON with clang:
#   fuzz_lint     validator::lint_shader, both stages, --target webgl1 and gles2
#   fuzz_compile  validator::compile_to_spirv, both stages, then inspect_spirv and disassemble
#   fuzz_port     validator::port_shader, both stages, one of the five targets per input
#   fuzz_scene    scene::read_scene on a file in /dev/shm
#   fuzz_mesh     scene::read_mesh_file on an OBJ file in /dev/shm, with each normal source
#   fuzz_sources  sources::extract_shaders on JavaScript, TypeScript and HTML
#   fuzz_texture  scene::read_png_texture on a PNG file in /dev/shm, with and without flip_y
# scripts/fuzz.sh configures build-fuzz with clang-14 and runs each for a given time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHADECHECK_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14, "
                      "or use scripts/fuzz.sh")
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer everywhere the fuzzers reach: the libraries get
# the coverage instrumentation (fuzzer-no-link) and the sanitizers; their link option carries the
# sanitizer runtimes to whatever else links them in this build (the CLI, the runner). UBSan does
# not recover, so undefined behaviour is a crash the fuzzer keeps. glslang, SPIRV-Tools,
# SPIRV-Cross and toml++'s compiled parts are Debian's, uninstrumented: a fault in them shows as
# a signal (SEGV, abort) rather than as an ASan report. UBSan's vptr check is off: it needs the
# typeinfo of every polymorphic class it sees, and Debian's glslang is built without RTTI (the
# link fails on `typeinfo for glslang::TIntermBinary`).
set(SHADECHECK_FUZZ_SANITIZE address,undefined)
set(SHADECHECK_FUZZ_FLAGS -fsanitize=${SHADECHECK_FUZZ_SANITIZE} -fno-sanitize=vptr -fno-sanitize-recover=undefined
                          -fno-omit-frame-pointer -g)
foreach(lib shadecheck_report shadecheck_scene shadecheck_validator shadecheck_sources)
  target_compile_options(${lib} PRIVATE ${SHADECHECK_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
  target_link_options(${lib} INTERFACE -fsanitize=${SHADECHECK_FUZZ_SANITIZE} -fno-sanitize=vptr)
endforeach()

add_custom_target(fuzz)  # `cmake --build build-fuzz --target fuzz` builds every fuzzer
function(shadecheck_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${SHADECHECK_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${SHADECHECK_FUZZ_SANITIZE} -fno-sanitize=vptr)
  target_compile_definitions(${name} PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shadecheck_target_warnings(${name})
  add_dependencies(fuzz ${name})
endfunction()

# The shader targets mutate with the structure-aware GLSL mutator. Its libFuzzer hooks
# (glsl_custom_mutator.cpp) are compiled into each target, not taken from a library: libFuzzer
# refers to them weakly, and a weak reference does not pull a member out of a static archive.
add_library(shadecheck_glsl_mutator STATIC glsl_mutator.cpp)
target_link_libraries(shadecheck_glsl_mutator PUBLIC shadecheck_validator)
target_compile_options(shadecheck_glsl_mutator PRIVATE ${SHADECHECK_FUZZ_FLAGS})
shadecheck_target_warnings(shadecheck_glsl_mutator)
set(shader_targets fuzz_lint fuzz_compile)
if(EXISTS ${PROJECT_SOURCE_DIR}/validator/port.h)
  list(APPEND shader_targets fuzz_port)
endif()
foreach(name ${shader_targets})
  shadecheck_add_fuzzer(${name} LIBS shadecheck_validator shadecheck_glsl_mutator)
  target_sources(${name} PRIVATE glsl_custom_mutator.cpp)
endforeach()
shadecheck_add_fuzzer(fuzz_scene LIBS shadecheck_scene)
shadecheck_add_fuzzer(fuzz_mesh LIBS shadecheck_scene)
shadecheck_add_fuzzer(fuzz_sources LIBS shadecheck_sources shadecheck_report)
shadecheck_add_fuzzer(fuzz_texture LIBS shadecheck_scene)

# ctest in build-fuzz (never in the default build, which needs no clang): for each target, the
# inputs of fixed faults (fuzz/regressions/TARGET) replayed once each, and a 5-second fuzz
# smoke from the committed seeds, label "fuzz". scripts/fuzz.sh is the longer run.
set(SHADECHECK_FUZZ_SMOKE_SECONDS 5 CACHE STRING "Seconds of fuzzing per target in the ctest smoke")
foreach(target lint compile port scene mesh sources texture)
  if(NOT TARGET fuzz_${target})
    continue()
  endif()
  set(dict ${PROJECT_SOURCE_DIR}/fuzz/dict/glsl.dict)
  if(target STREQUAL "scene")
    set(dict ${PROJECT_SOURCE_DIR}/fuzz/dict/toml.dict)
  elseif(target STREQUAL "mesh")
    set(dict ${PROJECT_SOURCE_DIR}/fuzz/dict/obj.dict)
  elseif(target STREQUAL "texture")
    set(dict ${PROJECT_SOURCE_DIR}/fuzz/dict/png.dict)
  elseif(target STREQUAL "sources")
    set(dict ${PROJECT_SOURCE_DIR}/fuzz/dict/sources.dict)
  endif()
  set(env "ASAN_OPTIONS=detect_leaks=1" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
          "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/fuzz/lsan.supp")
  file(GLOB regressions LIST_DIRECTORIES false CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/regressions/${target}/*)
  list(FILTER regressions EXCLUDE REGEX "\\.md$")
  if(regressions)
    add_test(NAME fuzz_${target}_regressions COMMAND fuzz_${target} -runs=1 ${regressions})
    set_tests_properties(fuzz_${target}_regressions PROPERTIES LABELS fuzz ENVIRONMENT "${env}" TIMEOUT 300)
  endif()
  set(work ${CMAKE_CURRENT_BINARY_DIR}/smoke/${target})
  file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
  add_test(NAME fuzz_${target}_smoke
           COMMAND fuzz_${target} -max_total_time=${SHADECHECK_FUZZ_SMOKE_SECONDS} -timeout=25 -rss_limit_mb=2560
                   -max_len=8192 -dict=${dict} -artifact_prefix=${work}/artifacts/ -print_final_stats=1
                   ${work}/corpus ${PROJECT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz_${target}_smoke PROPERTIES LABELS fuzz ENVIRONMENT "${env}" TIMEOUT 300)
endforeach()
