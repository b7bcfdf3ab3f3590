// The runner on OSMesa llvmpipe: pixels, float readback, strict binding, diagnostics,
// transform feedback and what BackendInfo records.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "runner/backend.h"
#include "support.h"

namespace shadecheck::runner {
namespace {

using testing::cube_request;
using testing::dump;
using testing::has;

const char* const kConstantFragment = R"(#version 100
precision mediump float;
varying vec4 v_Color;
void main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }
)";

class RunnerLlvmpipe : public testing::SuiteBackend<BackendKind::Llvmpipe> {};

TEST_F(RunnerLlvmpipe, ConstantColourCubeCoversCentreAndLeavesCornerClear) {
  Diagnostics diagnostics;
  const auto frame = backend_->draw(cube_request(kConstantFragment), diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_FALSE(diagnostics.has_errors());
  ASSERT_EQ(frame->width, 400);
  ASSERT_EQ(frame->rgba.size(), 400u * 400u * 4u);
  EXPECT_EQ(frame->pixel(200, 200), (std::array<float, 4>{0.25F, 0.5F, 0.75F, 1.0F}));
  EXPECT_EQ(frame->pixel(0, 0), (std::array<float, 4>{0.1F, 0.2F, 0.3F, 1.0F}));
  EXPECT_EQ(frame->pixel(399, 399), (std::array<float, 4>{0.1F, 0.2F, 0.3F, 1.0F}));
  EXPECT_GT(frame->frame_ms, 0.0);
  std::cout << "400x400 cube on llvmpipe: first frame " << frame->first_frame_ms << " ms, steady "
            << frame->frame_ms << " ms\n";
}

TEST_F(RunnerLlvmpipe, VaryingColourReachesThePixels) {
  const char* fragment =
      "#version 100\nprecision mediump float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = v_Color; }\n";
  Diagnostics diagnostics;
  const auto frame = backend_->draw(cube_request(fragment), diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_EQ(frame->pixel(200, 200), (std::array<float, 4>{1.0F, 0.0F, 0.0F, 1.0F}));
}

TEST_F(RunnerLlvmpipe, HighpOutputIsNotQuantised) {
  const char* fragment =
      "#version 100\nprecision highp float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = vec4(0.123456789, 2.5, -0.5, 1.0); }\n";
  Diagnostics diagnostics;
  const auto frame = backend_->draw(cube_request(fragment), diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  const auto p = frame->pixel(200, 200);
  EXPECT_LT(std::abs(p[0] - 0.123456789F), 1e-6F) << p[0];
  // No clamping on the way back: the canvas clamp is the verifier's model, not the runner's.
  EXPECT_EQ(p[1], 2.5F);
  EXPECT_EQ(p[2], -0.5F);
}

TEST_F(RunnerLlvmpipe, RowsComeBackBottomToTop) {
  const char* fragment =
      "#version 100\nprecision highp float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = vec4(gl_FragCoord.xy, 0.0, 1.0); }\n";
  Diagnostics diagnostics;
  const auto frame = backend_->draw(cube_request(fragment), diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  // Pixel (x, y) of FrameResult is the fragment with gl_FragCoord (x + 0.5, y + 0.5).
  for (int y : {150, 200, 250}) {
    const auto p = frame->pixel(190, y);
    EXPECT_EQ(p[0], 190.5F);
    EXPECT_EQ(p[1], static_cast<float>(y) + 0.5F);
  }
}

TEST_F(RunnerLlvmpipe, MissingUniformIsAnErrorNamingIt) {
  const char* fragment =
      "#version 100\nprecision mediump float;\nuniform vec4 u_Tint;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = v_Color * u_Tint; }\n";
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(cube_request(fragment), diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-missing-input", "'u_Tint'"))
      << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, MissingAttributeIsAnErrorNamingIt) {
  auto request = cube_request(kConstantFragment);
  request.attributes.erase("a_Color");
  const char* fragment =
      "#version 100\nprecision mediump float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = v_Color; }\n";
  request.fragment_source = fragment;
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(request, diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-missing-input", "'a_Color'"))
      << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, UnusedSuppliedInputsAreWarnings) {
  auto request = cube_request(kConstantFragment);  // v_Color unused: a_Color is optimised out
  request.uniforms["u_LightColor"] = UniformValue::of(glm::vec3(1.0F));
  Diagnostics diagnostics;
  const auto frame = backend_->draw(request, diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_FALSE(diagnostics.has_errors());
  EXPECT_TRUE(has(diagnostics, Severity::Warning, "backend-unused-input", "uniform 'u_LightColor'"))
      << dump(diagnostics);
  EXPECT_TRUE(has(diagnostics, Severity::Warning, "backend-unused-input", "attribute 'a_Color'"))
      << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, UniformOfTheWrongTypeIsAnError) {
  auto request = cube_request(kConstantFragment);
  request.uniforms["u_MvpMatrix"] = UniformValue::of(glm::mat3(1.0F));
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(request, diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-input-type", "'u_MvpMatrix'"))
      << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, CompileFailureIsADiagnosticWithItsLine) {
  const char* fragment =
      "#version 100\nprecision mediump float;\n"
      "void main() { gl_FragColor = undeclared_thing; }\n";
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(cube_request(fragment), diagnostics));
  ASSERT_TRUE(has(diagnostics, Severity::Error, "backend-compile", "undeclared_thing"))
      << dump(diagnostics);
  const Diagnostic& d = diagnostics.items().front();
  EXPECT_EQ(d.file, "test.frag");
  EXPECT_EQ(d.line, 3);
}

TEST_F(RunnerLlvmpipe, LinkFailureIsADiagnostic) {
  const char* fragment =
      "#version 100\nprecision mediump float;\nvarying vec4 v_Missing;\n"
      "void main() { gl_FragColor = v_Missing; }\n";
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(cube_request(fragment), diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-link", "v_Missing")) << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, TransformFeedbackReturnsEachVertexOnce) {
  auto request = cube_request(
      "#version 100\nprecision mediump float;\nvarying vec4 v_Color;\n"
      "void main() { gl_FragColor = v_Color; }\n");
  request.captured_varyings = {"v_Color", "gl_Position"};  // gl_Position comes first regardless
  Diagnostics diagnostics;
  const auto frame = backend_->draw(request, diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  ASSERT_EQ(frame->varyings.size(), 2u);
  EXPECT_EQ(frame->varyings[0].name, "gl_Position");
  const CapturedVarying* position = frame->varying("gl_Position");
  ASSERT_NE(position, nullptr);
  ASSERT_EQ(position->components, 4);
  ASSERT_EQ(position->values.size(), 24u * 4u);
  const glm::dmat4 mvp(testing::cube_mvp());
  for (std::size_t v = 0; v < 24; ++v) {
    const glm::dvec4 expected = mvp * glm::dvec4(glm::dvec3(request.mesh.positions[v]), 1.0);
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(position->at(v, c), expected[c], 1e-5) << "vertex " << v << " component " << c;
  }
  const CapturedVarying* color = frame->varying("v_Color");
  ASSERT_NE(color, nullptr);
  ASSERT_EQ(color->components, 4);
  EXPECT_EQ(color->at(23, 0), 1.0F);
  EXPECT_EQ(color->at(23, 3), 1.0F);
}

TEST_F(RunnerLlvmpipe, CapturingAnUnknownVaryingIsAnError) {
  auto request = cube_request(kConstantFragment);
  request.captured_varyings = {"v_NoSuchThing"};
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(request, diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-capture")) << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, AbsurdSizesAndBadMeshesAreRejected) {
  for (auto [w, h] : {std::pair{0, 400}, std::pair{400, 9000}, std::pair{-3, -3}}) {
    auto request = cube_request(kConstantFragment);
    request.width = w;
    request.height = h;
    Diagnostics diagnostics;
    EXPECT_FALSE(backend_->draw(request, diagnostics));
    EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-size")) << w << "x" << h;
  }
  auto request = cube_request(kConstantFragment);
  request.mesh.indices.back() = 24;
  Diagnostics diagnostics;
  EXPECT_FALSE(backend_->draw(request, diagnostics));
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-mesh", "index 24")) << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, BackendInfoRecordsTheDriver) {
  const BackendInfo& info = backend_->info();
  EXPECT_EQ(info.kind, BackendKind::Llvmpipe);
  EXPECT_NE(info.renderer.find("llvmpipe"), std::string::npos) << info.renderer;
  EXPECT_FALSE(info.version.empty());
  EXPECT_FALSE(info.vendor.empty());
  EXPECT_FALSE(info.shading_language_version.empty());
  EXPECT_EQ(info.subpixel_bits, 8);
  EXPECT_TRUE(info.fragment.high_float.queried);
  EXPECT_EQ(info.fragment.high_float.precision, 23);
  EXPECT_EQ(info.fragment.high_float.range_max, 127);
  std::cout << info.renderer << " | " << info.version << " | " << info.vendor << " | GLSL "
            << info.shading_language_version << "\n";
  for (const auto& [stage, p] :
       {std::pair{"vertex", info.vertex}, std::pair{"fragment", info.fragment}})
    std::cout << stage << ": claimed low/medium/high precision " << p.low_float.precision << "/"
              << p.medium_float.precision << "/" << p.high_float.precision << " (range max "
              << p.low_float.range_max << "/" << p.medium_float.range_max << "/"
              << p.high_float.range_max << "), measured " << p.lowp_mantissa_bits << "/"
              << p.mediump_mantissa_bits << "/" << p.highp_mantissa_bits << "\n";
}

TEST_F(RunnerLlvmpipe, CanariesMeasureTheMantissa) {
  const BackendInfo& info = backend_->info();
  EXPECT_GE(info.fragment.highp_mantissa_bits, 23);
  EXPECT_GE(info.vertex.highp_mantissa_bits, 23);
  // fp16 (10 bits) on CPUs with F16C, fp32 without: either meets GLSL ES's 2^-10 minimum.
  EXPECT_GE(info.fragment.mediump_mantissa_bits, 10);
  EXPECT_GE(info.vertex.mediump_mantissa_bits, 10);
}

TEST_F(RunnerLlvmpipe, TheOtherDriverIsRefusedInThisProcess) {
  Diagnostics diagnostics;
  EXPECT_EQ(make_backend(BackendKind::Softpipe, diagnostics), nullptr);
  EXPECT_TRUE(has(diagnostics, Severity::Error, "backend-driver-locked", "llvmpipe"))
      << dump(diagnostics);
}

TEST_F(RunnerLlvmpipe, ASecondContextOfTheSameDriverWorksBesideTheFirst) {
  Diagnostics diagnostics;
  auto second = make_backend(BackendKind::Llvmpipe, diagnostics);
  ASSERT_NE(second, nullptr) << dump(diagnostics);
  ASSERT_TRUE(second->draw(cube_request(kConstantFragment), diagnostics)) << dump(diagnostics);
  second.reset();
  const auto frame = backend_->draw(cube_request(kConstantFragment), diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_EQ(frame->pixel(200, 200)[2], 0.75F);
}

TEST(RunnerBackendKind, NamesRoundTrip) {
  for (BackendKind kind : {BackendKind::Llvmpipe, BackendKind::Softpipe, BackendKind::Egl})
    EXPECT_EQ(backend_kind_from_string(to_string(kind)), kind);
  EXPECT_EQ(backend_kind_from_string("swiftshader"), std::nullopt);
  EXPECT_TRUE(backend_available(BackendKind::Llvmpipe));
}

}  // namespace
}  // namespace shadecheck::runner
