shadecheck_add_unit_test(isolation_tests
  SOURCES worker_pool_test.cpp
  LIBS shadecheck_isolation shadecheck_report)
