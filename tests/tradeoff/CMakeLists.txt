# The tradeoff's pieces without GL (the analytic sphere, the figures, the front, the variants),
# then the sweep on real backends (a binary of its own: run_isolated forks, so its process makes
# no GL context), then the two commands as a user runs them.
shadecheck_add_unit_test(tradeoff_tests
  SOURCES analytic_sphere_test.cpp measure_test.cpp pareto_test.cpp programs_test.cpp runner_additions_test.cpp
  LIBS shadecheck_tradeoff)
shadecheck_add_unit_test(tradeoff_sweep_tests SOURCES sweep_test.cpp LIBS shadecheck_tradeoff)
shadecheck_add_unit_test(tradeoff_cli_tests
  SOURCES cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/e2e/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(tradeoff_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/e2e)
target_compile_definitions(tradeoff_cli_tests PRIVATE SHADECHECK_CLI="$<TARGET_FILE:shadecheck>")
add_dependencies(tradeoff_cli_tests shadecheck)
# The plot decoded from its PNG: axes, labels and markers where the scales put the points.
shadecheck_add_unit_test(tradeoff_plot_tests SOURCES plot_test.cpp LIBS shadecheck_tradeoff PNG::PNG)
