// Clipping to the view volume as Mesa's draw module does it (reference/clip.h), and culling.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference/clip.h"
#include "reference/rasterizer.h"

namespace shadecheck::reference {
namespace {

std::array<ClipVertex, 3> corners(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  return {ClipVertex{a, {1, 0, 0}}, ClipVertex{b, {0, 1, 0}}, ClipVertex{c, {0, 0, 1}}};
}

const glm::vec4 kA(-0.5F, -0.5F, 0.0F, 1.0F), kB(0.5F, -0.5F, 0.0F, 1.0F),
    kC(0.0F, 0.5F, 0.0F, 1.0F);

TEST(ViewVolumeClip, KeepsATriangleWhollyInside) {
  const ClippedPolygon p = clip_to_view_volume(corners(kA, kB, kC));
  ASSERT_EQ(p.count, 3);
  EXPECT_FALSE(p.clipped);
  EXPECT_EQ(p.v[1].clip, kB);
  EXPECT_EQ(p.v[1].weights, (std::array<double, 3>{0, 1, 0}));
}

TEST(ViewVolumeClip, NewVerticesLieOnThePlaneAndKeepTheirWeights) {
  const glm::vec4 far(3.0F, 0.0F, 0.2F, 1.0F);  // beyond x = w
  const auto in = corners(kA, far, kC);
  const ClippedPolygon p = clip_to_view_volume(in);
  ASSERT_EQ(p.count, 4);
  EXPECT_TRUE(p.clipped);
  int on_plane = 0;
  for (int i = 0; i < p.count; ++i) {
    const ClipVertex& v = p.v[static_cast<std::size_t>(i)];
    EXPECT_LE(v.clip.x, v.clip.w * 1.000001F);
    if (std::fabs(v.clip.x - v.clip.w) < 1e-6F) ++on_plane;
    // Clip space is linear in the attributes: the weights rebuild the position.
    glm::dvec4 rebuilt(0.0);
    double sum = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      rebuilt += v.weights[k] * glm::dvec4(in[k].clip);
      sum += v.weights[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(rebuilt[c], v.clip[c], 1e-6) << i << " " << c;
  }
  EXPECT_EQ(on_plane, 2);
}

TEST(ViewVolumeClip, DropsWhatIsWhollyOutsideOrNotFinite) {
  EXPECT_EQ(clip_to_view_volume(corners({2, 0, 0, 1}, {3, 0, 0, 1}, {2, 1, 0, 1})).count, 0);
  // A NaN distance on a plane being clipped: draw discards the triangle.
  EXPECT_EQ(clip_to_view_volume(corners({NAN, 0, 0, 1}, {3, 0, 0, 1}, kC)).count, 0);
}

TEST(ViewVolumeClip, TheRasterizerDrawsOnlyInsideTheViewport) {
  // A triangle ten canvases wide: every window vertex it rasterises lies on the canvas.
  const std::vector<glm::vec4> clip{{-10, -0.5F, 0, 1}, {10, -0.5F, 0, 1}, {0, 0.9F, 0, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  for (const auto& o : {llvmpipe_rasterizer(32, 32), softpipe_rasterizer(32, 32)}) {
    Rasterizer r(o);
    r.draw(clip, indices);
    ASSERT_GE(r.triangles().size(), 2u);
    for (const RasterTriangle& t : r.triangles()) {
      EXPECT_TRUE(t.clipped);
      for (const WindowVertex& v : t.v) {
        EXPECT_GE(v.x, -1e-4F);
        EXPECT_LE(v.x, 32.0001F);
      }
    }
    int covered = 0;
    for (const PixelHit& h : r.all_hits()) covered += h.fragments;
    EXPECT_GT(covered, 32 * 16);
  }
}

// A triangle counter-clockwise in window coordinates (y up), and the same one clockwise.
const std::vector<glm::vec4> kCounterClockwise{
    {-0.8F, -0.8F, 0, 1}, {0.8F, -0.8F, 0, 1}, {-0.8F, 0.8F, 0, 1}};
const std::vector<glm::vec4> kClockwise{
    {-0.8F, -0.8F, 0, 1}, {-0.8F, 0.8F, 0, 1}, {0.8F, -0.8F, 0, 1}};

int fragments(RasterizerOptions o, scene::CullFace cull, const std::vector<glm::vec4>& clip) {
  o.cull_face = cull;
  Rasterizer r(o);
  r.draw(clip, std::vector<std::uint32_t>{0, 1, 2});
  int n = 0;
  for (const PixelHit& h : r.all_hits()) n += h.fragments;
  return n;
}

TEST(Culling, BackCullsClockwiseAndFrontCullsCounterClockwise) {
  for (const auto& o : {llvmpipe_rasterizer(16, 16), softpipe_rasterizer(16, 16)}) {
    const int all = fragments(o, scene::CullFace::None, kCounterClockwise);
    ASSERT_GT(all, 50);
    EXPECT_EQ(fragments(o, scene::CullFace::None, kClockwise), all);
    EXPECT_EQ(fragments(o, scene::CullFace::Back, kCounterClockwise), all);
    EXPECT_EQ(fragments(o, scene::CullFace::Back, kClockwise), 0);
    EXPECT_EQ(fragments(o, scene::CullFace::Front, kCounterClockwise), 0);
    EXPECT_EQ(fragments(o, scene::CullFace::Front, kClockwise), all);
  }
}

TEST(Culling, AClippedTriangleKeepsItsFacing) {
  // Counter-clockwise, crossing the right edge of the viewport: its pieces are front faces too.
  const std::vector<glm::vec4> crossing{
      {-0.8F, -0.8F, 0, 1}, {3.0F, -0.8F, 0, 1}, {-0.8F, 0.8F, 0, 1}};
  for (const auto& o : {llvmpipe_rasterizer(16, 16), softpipe_rasterizer(16, 16)}) {
    const int all = fragments(o, scene::CullFace::None, crossing);
    ASSERT_GT(all, 50);
    EXPECT_EQ(fragments(o, scene::CullFace::Back, crossing), all);
    EXPECT_EQ(fragments(o, scene::CullFace::Front, crossing), 0);
  }
}

}  // namespace
}  // namespace shadecheck::reference
