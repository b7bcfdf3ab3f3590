# `shadecheck tradeoff` and `advise`: speed against accuracy over the sphere and cube scenes
# (docs/tradeoff.md). Built on the check: its plans, runner and verdicts, and the analytic sphere.
# The plots are drawn with cairo (docs/tradeoff.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(shadecheck_tradeoff
  names.cpp
  programs.cpp
  measure.cpp
  sweep.cpp
  pareto.cpp
  fit.cpp
  report_json.cpp
  report_markdown.cpp
  report_html.cpp
  plot.cpp
)
target_include_directories(shadecheck_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_tradeoff PUBLIC shadecheck_check shadecheck_runner shadecheck_reference
                      shadecheck_scene shadecheck_validator shadecheck_report nlohmann_json::nlohmann_json
                      fmt::fmt glm::glm PRIVATE PkgConfig::CAIRO)
shadecheck_target_warnings(shadecheck_tradeoff)
