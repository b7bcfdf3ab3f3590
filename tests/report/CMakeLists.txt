# UTF-8 validation and escaping, every diagnostic renderer fed hostile text, and the PNG images.
shadecheck_add_unit_test(report_tests
  SOURCES utf8_test.cpp hostile_render_test.cpp png_test.cpp
  LIBS shadecheck_report nlohmann_json::nlohmann_json PNG::PNG)
