# UTF-8 validation and escaping, and every diagnostic renderer fed hostile text.
shadecheck_add_unit_test(report_tests
  SOURCES utf8_test.cpp hostile_render_test.cpp
  LIBS shadecheck_report nlohmann_json::nlohmann_json)
