# The CPU reference: the oracle the shaders are judged against (lighting, rasterizer,
# evaluation, tolerances). No GL header and no shader text: it evaluates the scene's model.
add_library(shadecheck_reference
  analytic_sphere.cpp
  batch.cpp
  clip.cpp
  evaluate.cpp
  frame_reference.cpp
  host.cpp
  lighting.cpp
  propagation.cpp
  rasterizer.cpp
  thread_team.cpp
  tolerance.cpp
)
target_include_directories(shadecheck_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_reference PUBLIC shadecheck_scene shadecheck_report glm::glm fmt::fmt)
shadecheck_target_warnings(shadecheck_reference)
