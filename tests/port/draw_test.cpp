// The ports run: each chapter program and its port to every target are drawn with the same
// scene, the same mesh and the same uniforms (check::plan_program, bound by the source's names,
// which the ports keep), on llvmpipe and softpipe, in the runner's own compatibility context,
// and the images are compared pixel by pixel. This is not the conformance check (`check --port`
// judges ports against the reference); it shows that a port draws what its source draws.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "chapter.h"
#include "check/plan.h"
#include "runner/isolated_run.h"
#include "scene/scene_reader.h"
#include "validator/reflect.h"

namespace shadecheck::test {
namespace {

using validator::PortTarget;

struct Drawn {
  std::string name;  // "glsl330 LightedCube"
  PortTarget target = PortTarget::Glsl330;
  std::size_t original = 0;  // index of the source program's draw
  std::size_t port = 0;
};

// The largest difference in any channel of any pixel.
float max_difference(const runner::FrameResult& a, const runner::FrameResult& b) {
  if (a.rgba.size() != b.rgba.size()) return INFINITY;
  float worst = 0.0F;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    worst = std::max(worst, std::fabs(a.rgba[i] - b.rgba[i]));
  return worst;
}

void draw_and_compare(runner::BackendKind kind, float es_tolerance, float desktop_tolerance,
                      bool with_450) {
  std::vector<runner::DrawRequest> requests;
  std::vector<Drawn> pairs;
  for (const auto& file :
       scene::find_scene_files(std::string(SHADECHECK_SOURCE_DIR) + "/shaders")) {
    Diagnostics diags;
    const auto scene = scene::read_scene(file, diags);
    ASSERT_TRUE(scene.has_value()) << file;
    const auto vs =
        validator::load_source(scene->vertex_shader.string(), validator::Stage::Vertex, diags);
    const auto fs =
        validator::load_source(scene->fragment_shader.string(), validator::Stage::Fragment, diags);
    ASSERT_TRUE(vs && fs);
    const auto interface = validator::reflect_program(*vs, *fs, diags);
    ASSERT_TRUE(interface.has_value());
    auto plan = check::plan_program(*scene, *interface, vs->text, fs->text, diags);
    ASSERT_TRUE(plan.has_value()) << file;
    const std::size_t original = requests.size();
    requests.push_back(plan->request);
    for (const auto target : all_targets()) {
      if (target == PortTarget::Glsl450 && !with_450) continue;
      validator::PortOptions options;
      options.target = target;
      const auto port = validator::port_program(*vs, *fs, options, diags);
      ASSERT_TRUE(port.has_value()) << file;
      runner::DrawRequest request = plan->request;
      request.vertex_source = port->vertex.text;
      request.fragment_source = port->fragment.text;
      pairs.push_back(
          {std::string(validator::to_string(target)) + " " + file.stem().stem().string(), target,
           original, requests.size()});
      requests.push_back(std::move(request));
    }
  }
  runner::IsolationLimits limits;
  limits.timeout_seconds = 30.0;
  limits.requests_per_child = requests.size();
  const auto results = runner::run_isolated(kind, requests, limits);
  ASSERT_EQ(results.size(), requests.size());
  std::map<PortTarget, float> worst;
  for (const auto& p : pairs) {
    SCOPED_TRACE(p.name);
    const auto& a = results[p.original];
    const auto& b = results[p.port];
    ASSERT_EQ(a.status, runner::RunStatus::Ok);
    ASSERT_EQ(b.status, runner::RunStatus::Ok)
        << (b.diagnostics.empty() ? "" : b.diagnostics.items()[0].message);
    const float d = max_difference(*a.frame, *b.frame);
    worst[p.target] = std::max(worst[p.target], d);
    EXPECT_LE(d, validator::is_es(p.target) ? es_tolerance : desktop_tolerance);
  }
  for (const auto& [target, d] : worst)
    std::cout << "  " << to_string(kind) << " " << validator::to_string(target)
              << ": largest difference " << d << "\n";
}

// llvmpipe runs mediump at fp16 (its canaries measure 10 mantissa bits). The ES ports keep
// mediump and the source's arithmetic, so they draw the same floats; the desktop ports dropped
// mediump and run in fp32, so they differ by the fp16 rounding of the lighting: 0.002 was
// measured, under one 8-bit step.
TEST(PortDraw, LlvmpipeDrawsThePortsLikeTheSources) {
  draw_and_compare(runner::BackendKind::Llvmpipe, 0.0F, 1.0F / 255.0F, true);
}

// softpipe computes everything in fp32, the sources too, so every port draws the same floats.
// GLSL 4.50 is beyond it (GL 3.3).
TEST(PortDraw, SoftpipeDrawsThePortsLikeTheSources) {
  draw_and_compare(runner::BackendKind::Softpipe, 0.0F, 0.0F, false);
}

}  // namespace
}  // namespace shadecheck::test
