// The runner on OSMesa softpipe, in a process of its own: Mesa fixes OSMesa's Gallium driver
// at the first context, so these cannot share a process with the llvmpipe tests.
#include <iostream>

#include <gtest/gtest.h>

#include "runner/backend.h"
#include "support.h"

namespace shadecheck::runner {
namespace {

using testing::dump;
using testing::has;

class RunnerSoftpipe : public testing::SuiteBackend<BackendKind::Softpipe> {};

TEST_F(RunnerSoftpipe, RendererIsSoftpipeAndComputesInFp32) {
  const BackendInfo& info = backend_->info();
  EXPECT_NE(info.renderer.find("softpipe"), std::string::npos) << info.renderer;
  EXPECT_EQ(info.subpixel_bits, 4);
  EXPECT_EQ(info.fragment.mediump_mantissa_bits, 23);
  EXPECT_EQ(info.vertex.mediump_mantissa_bits, 23);
  EXPECT_GE(info.fragment.highp_mantissa_bits, 23);
  std::cout << info.renderer << " | " << info.version << "\n";
  for (const auto& [stage, p] :
       {std::pair{"vertex", info.vertex}, std::pair{"fragment", info.fragment}})
    std::cout << stage << ": claimed " << p.low_float.precision << "/" << p.medium_float.precision
              << "/" << p.high_float.precision << ", measured " << p.lowp_mantissa_bits << "/"
              << p.mediump_mantissa_bits << "/" << p.highp_mantissa_bits << "\n";
}

TEST_F(RunnerSoftpipe, DrawsTheCube) {
  Diagnostics diagnostics;
  auto request = testing::cube_request(
      "#version 100\nprecision mediump float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = v_Color * 0.5; }\n");
  request.captured_varyings = {"v_Color"};
  const auto frame = backend_->draw(request, diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_EQ(frame->pixel(200, 200), (std::array<float, 4>{0.5F, 0.0F, 0.0F, 0.5F}));
  EXPECT_EQ(frame->pixel(0, 0), (std::array<float, 4>{0.1F, 0.2F, 0.3F, 1.0F}));
  ASSERT_NE(frame->varying("gl_Position"), nullptr);
  EXPECT_EQ(frame->varying("gl_Position")->values.size(), 24u * 4u);
  std::cout << "400x400 cube on softpipe: first frame " << frame->first_frame_ms << " ms, steady "
            << frame->frame_ms << " ms\n";
}

TEST_F(RunnerSoftpipe, LlvmpipeIsRefusedInThisProcess) {
  Diagnostics diagnostics;
  EXPECT_EQ(make_backend(BackendKind::Llvmpipe, diagnostics), nullptr);
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-driver-locked", "softpipe"))
      << dump(diagnostics);
}

}  // namespace
}  // namespace shadecheck::runner
