add_library(shadecheck_report
  diagnostic.cpp
  utf8.cpp
  file_kind.cpp
  render.cpp
  atomic_file.cpp
  output_dir.cpp
  png.cpp
  sarif.cpp
  codequality.cpp
  github_annotations.cpp
  diagnostic_wire.cpp
)
target_include_directories(shadecheck_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_report PUBLIC nlohmann_json::nlohmann_json fmt::fmt PRIVATE PNG::PNG)
shadecheck_target_warnings(shadecheck_report)
