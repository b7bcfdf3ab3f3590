shadecheck_add_unit_test(fastpath_tests
  SOURCES thread_team_test.cpp
  LIBS shadecheck_fastpath
)
