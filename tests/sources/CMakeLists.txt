shadecheck_add_unit_test(sources_tests
  SOURCES extract_test.cpp stage_test.cpp
  LIBS shadecheck_sources)
