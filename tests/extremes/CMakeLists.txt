# The extremes study (docs/extremes.md): the catalogue, the scene and reference extras it needs,
# and the whole catalogue through the CLI once (about 15 s on two cores).
shadecheck_add_unit_test(extremes_tests
  SOURCES catalogue_test.cpp scene_extras_test.cpp plan_extras_test.cpp robust_math_test.cpp study_cli_test.cpp ../e2e/run_cli.cpp
  LIBS shadecheck_extremes nlohmann_json::nlohmann_json)
target_include_directories(extremes_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/e2e)
target_compile_definitions(extremes_tests PRIVATE SHADECHECK_CLI="$<TARGET_FILE:shadecheck>")
add_dependencies(extremes_tests shadecheck)
