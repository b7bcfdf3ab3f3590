# The CPU reference: the oracle the shaders are judged against (lighting, rasterizer,
# evaluation, tolerances). No GL header and no shader text: it evaluates the scene's model.
add_library(shadecheck_reference
  analytic_sphere.cpp
  clip.cpp
  coverage_band.cpp
  evaluate.cpp
  frame_reference.cpp
  host.cpp
  lighting.cpp
  texture.cpp
  plane_setup.cpp
  propagation.cpp
  rasterizer.cpp
  coverage_rules.cpp
  tolerance.cpp
)
target_include_directories(shadecheck_reference PUBLIC ${PROJECT_SOURCE_DIR})
# The fast path's machinery (fastpath/) sits below: the batch kernels here are compiled with its
# lanes and copies per instruction set, and FrameSetup::team is one of its thread teams.
target_link_libraries(shadecheck_reference PUBLIC shadecheck_fastpath shadecheck_scene shadecheck_report glm::glm fmt::fmt)
shadecheck_target_warnings(shadecheck_reference)
# The frame pass's kernels live here and in shadecheck_check: -O3 (its inlining and unrolling of
# the batch code) takes 6-12% off a frame's reference and comparison against -O2 in check_bench's
# warm loop (docs/check-performance.md). -ffp-contract=off keeps every operation IEEE's.
shadecheck_optimise_hot(shadecheck_reference)
