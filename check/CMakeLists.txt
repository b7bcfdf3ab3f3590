add_library(shadecheck_check
  plan.cpp
  host_uniforms.cpp
  run_diff.cpp
  baseline.cpp
  retries.cpp
  backend_rasterizer.cpp
  read_program.cpp
  compare.cpp
  compare_pass.cpp
  frame_path.cpp
  verdict.cpp
  judge_frame.cpp
  coverage_diagnosis.cpp
  diagnosis.cpp
  open_answers.cpp
  fidelity.cpp
  conformance.cpp
  port_compare.cpp
  port_proof.cpp
  port_run.cpp
  parallel_run.cpp
  quiet_timing.cpp
  outcome_wire.cpp
  shard.cpp
  program_set.cpp
  screen.cpp
  report_json.cpp
  report_markdown.cpp
  report_html.cpp
  report_junit.cpp
)
target_include_directories(shadecheck_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_check PUBLIC shadecheck_runner shadecheck_reference shadecheck_fastpath shadecheck_scene
                      shadecheck_validator shadecheck_report shadecheck_isolation fmt::fmt glm::glm Threads::Threads)
shadecheck_target_warnings(shadecheck_check)
# The pass's comparison (see reference/CMakeLists.txt).
shadecheck_optimise_hot(shadecheck_check SOURCES compare_pass.cpp compare.cpp judge_frame.cpp)
