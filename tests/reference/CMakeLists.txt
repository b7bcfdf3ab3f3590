shadecheck_add_unit_test(reference_tests
  SOURCES
    precision_test.cpp
    half_round_test.cpp
    lighting_test.cpp
    rasterizer_test.cpp
    clip_test.cpp
    evaluate_test.cpp
    tolerance_test.cpp
    normalize_bound_test.cpp
    plane_setup_test.cpp
    term_bounds_test.cpp
  LIBS shadecheck_reference
)
