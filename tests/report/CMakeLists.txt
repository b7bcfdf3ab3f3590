# UTF-8 validation and escaping (report/utf8.h).
shadecheck_add_unit_test(report_tests SOURCES utf8_test.cpp LIBS shadecheck_report)
