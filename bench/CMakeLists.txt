# validator_bench: the in-process validator (lint + SPIR-V pipeline) against one glslangValidator
# process per shader, on the chapter's shaders. A plain timed comparison; see bench/README.md.
find_program(SHADECHECK_GLSLANG_VALIDATOR glslangValidator)

add_executable(validator_bench validator_bench.cpp)
target_link_libraries(validator_bench PRIVATE shadecheck_validator fmt::fmt)
target_compile_definitions(validator_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SHADECHECK_GLSLANG_VALIDATOR)
  target_compile_definitions(validator_bench PRIVATE
    SHADECHECK_GLSLANG_VALIDATOR="${SHADECHECK_GLSLANG_VALIDATOR}")
endif()
shadecheck_target_warnings(validator_bench)

# port_bench: `shadecheck port`'s library path (all chapter programs, all targets, one process)
# against glslangValidator, spirv-val, spirv-opt and spirv-cross, one process each per shader.
add_executable(port_bench port_bench.cpp)
target_link_libraries(port_bench PRIVATE shadecheck_validator fmt::fmt)
target_compile_definitions(port_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_target_warnings(port_bench)

# tradeoff_bench: the timing kernels of `shadecheck tradeoff` under Google Benchmark (one frame of
# the sphere per evaluation, divisions and index width on one backend; the analytic reference;
# the error figures). See bench/README.md.
find_package(benchmark CONFIG)
if(benchmark_FOUND AND TARGET shadecheck_tradeoff)
  add_executable(tradeoff_bench tradeoff_bench.cpp)
  target_link_libraries(tradeoff_bench PRIVATE shadecheck_tradeoff benchmark::benchmark)
  target_compile_definitions(tradeoff_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shadecheck_target_warnings(tradeoff_bench)
endif()

# check_bench: the backend's steady frame against the reference + comparison of the same frame
# (check::judge_frame), per chapter program and backend, interleaved in one process per backend.
if(TARGET shadecheck_extremes)
  add_executable(check_bench check_bench.cpp)
  target_link_libraries(check_bench PRIVATE shadecheck_extremes shadecheck_check fmt::fmt)
  target_compile_definitions(check_bench PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shadecheck_target_warnings(check_bench)
endif()
