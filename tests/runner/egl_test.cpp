// The surfaceless EGL backend, in a process of its own. Skipped where the build has no EGL or
// the machine offers no surfaceless display.
#include <iostream>

#include <gtest/gtest.h>

#include "runner/backend.h"
#include "support.h"

namespace shadecheck::runner {
namespace {

using testing::dump;

TEST(RunnerEgl, DrawsTheCubeWithoutASurface) {
  if (!backend_available(BackendKind::Egl)) GTEST_SKIP() << "built without libEGL";
  Diagnostics diagnostics;
  auto backend = make_backend(BackendKind::Egl, diagnostics);
  if (backend == nullptr) GTEST_SKIP() << "no surfaceless EGL display here: " << dump(diagnostics);
  const BackendInfo& info = backend->info();
  EXPECT_EQ(info.kind, BackendKind::Egl);
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.fragment.highp_mantissa_bits, 23);
  std::cout << "EGL: " << info.renderer << " | " << info.version << "\n";
  const auto frame =
      backend->draw(testing::cube_request("#version 100\nprecision mediump float;\n"
                                          "void main() { gl_FragColor = vec4(0.25); }\n"),
                    diagnostics);
  ASSERT_TRUE(frame) << dump(diagnostics);
  EXPECT_EQ(frame->pixel(200, 200), (std::array<float, 4>{0.25F, 0.25F, 0.25F, 0.25F}));
  EXPECT_EQ(frame->pixel(0, 0), (std::array<float, 4>{0.1F, 0.2F, 0.3F, 1.0F}));
}

TEST(RunnerEgl, OsmesaAndEglLiveInOneProcess) {
  if (!backend_available(BackendKind::Egl)) GTEST_SKIP() << "built without libEGL";
  Diagnostics diagnostics;
  auto egl = make_backend(BackendKind::Egl, diagnostics);
  if (egl == nullptr) GTEST_SKIP() << "no surfaceless EGL display here: " << dump(diagnostics);
  auto osmesa = make_backend(BackendKind::Llvmpipe, diagnostics);
  ASSERT_NE(osmesa, nullptr) << dump(diagnostics);
  const auto request = testing::cube_request(
      "#version 100\nprecision highp float;\n"
      "void main() { gl_FragColor = vec4(0.123456789); }\n");
  const auto a = egl->draw(request, diagnostics);
  const auto b = osmesa->draw(request, diagnostics);
  ASSERT_TRUE(a && b) << dump(diagnostics);
  EXPECT_EQ(a->pixel(200, 200), b->pixel(200, 200));
}

}  // namespace
}  // namespace shadecheck::runner
