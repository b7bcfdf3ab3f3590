// Frames made from the reference itself, as a backend would return them, for judging in tests.
#pragma once

#include "../reference/chapter_scenes.h"
#include "check/conformance.h"

namespace shadecheck::check::testing {

// The exact image (RGBA32F, sentinel alpha where nothing is drawn) and the vertex outputs as
// transform feedback captures them.
inline runner::FrameResult frame_of(const ProgramPlan& plan,
                                    const reference::RasterizerOptions& raster) {
  reference::EvaluationOptions o;
  o.raster = raster;
  const auto image =
      reference::evaluate(plan.scene, plan.request.mesh, reference::host_matrices(plan.scene), o);
  runner::FrameResult f;
  f.width = image.width;
  f.height = image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto& p = image.at(x, y);
      for (int c = 0; c < 4; ++c) f.rgba.push_back(static_cast<float>(p.rgba[c]));
      if (!p.covered) f.rgba.back() = kCoverageSentinelAlpha;
    }
  runner::CapturedVarying color{"v_Color", 4, {}};
  for (const auto& v : image.vertices)
    for (int c = 0; c < 4; ++c) color.values.push_back(static_cast<float>(v.color[c]));
  f.varyings.push_back(color);
  return f;
}

inline runner::BackendInfo softpipe_info() {
  runner::BackendInfo info;
  info.kind = runner::BackendKind::Softpipe;
  info.renderer = "softpipe";
  info.fragment.mediump_mantissa_bits = 23;
  return info;
}

inline ProgramPlan plan_of(const reference::testing::ChapterScene& c) {
  ProgramPlan plan;
  plan.scene = c.scene;
  plan.request.mesh = c.mesh;
  return plan;
}

}  // namespace shadecheck::check::testing
