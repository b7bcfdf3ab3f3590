shadecheck_add_unit_test(validator_tests
  SOURCES tokens_test.cpp lift_test.cpp packing_test.cpp messages_test.cpp linter_test.cpp limits_test.cpp source_test.cpp
          es3_pipeline_test.cpp
  LIBS shadecheck_validator)
