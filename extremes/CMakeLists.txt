# The extremes study (docs/extremes.md): a catalogue of extreme scenes run on both
# backends and on the reference, each given one verdict, with robust variants measured too.
add_library(shadecheck_extremes
  catalogue.cpp
  host_change.cpp
  census.cpp
  run_study.cpp
  verdict.cpp
  study_json.cpp
  study_report.cpp
  study_html.cpp
)
target_include_directories(shadecheck_extremes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_extremes PUBLIC shadecheck_check shadecheck_runner shadecheck_reference
                      shadecheck_scene shadecheck_validator shadecheck_report nlohmann_json::nlohmann_json
                      fmt::fmt glm::glm tomlplusplus::tomlplusplus)
shadecheck_target_warnings(shadecheck_extremes)
