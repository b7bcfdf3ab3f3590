# UTF-8 validation and escaping, every diagnostic renderer fed hostile text, the PNG images, and
# the HTML page with its pixel planes.
shadecheck_add_unit_test(report_tests
  SOURCES utf8_test.cpp hostile_render_test.cpp png_test.cpp html_page_test.cpp
  LIBS shadecheck_report nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB)

# check --report's index.html and pixel files, read back against results.json.
shadecheck_add_unit_test(report_cli_tests
  SOURCES html_report_test.cpp ../e2e/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(report_cli_tests PRIVATE SHADECHECK_CLI="$<TARGET_FILE:shadecheck>")
add_dependencies(report_cli_tests shadecheck)

# check --retries on real draws: flaky where the tries disagree, the verdict kept where they agree.
shadecheck_add_unit_test(retries_tests SOURCES retries_test.cpp LIBS shadecheck_check)
