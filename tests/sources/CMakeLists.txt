shadecheck_add_unit_test(sources_tests
  SOURCES extract_test.cpp stage_test.cpp excerpt_test.cpp preprocess_test.cpp
          conditionals_test.cpp pairing_test.cpp
  LIBS shadecheck_sources)
target_link_libraries(sources_tests PRIVATE shadecheck_report shadecheck_validator)

# The CLI on JavaScript, TypeScript and HTML files, and docs/sources.md's examples.
shadecheck_add_unit_test(sources_cli_tests
  SOURCES cli_test.cpp cli_habits_test.cpp lint_depfile_test.cpp positions_test.cpp doc_examples_test.cpp ${PROJECT_SOURCE_DIR}/tests/e2e/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(sources_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/e2e)
target_compile_definitions(sources_cli_tests PRIVATE SHADECHECK_CLI="$<TARGET_FILE:shadecheck>")
add_dependencies(sources_cli_tests shadecheck)
