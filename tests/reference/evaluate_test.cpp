// The reference image of the chapter's scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "chapter_scenes.h"
#include "reference/evaluate.h"

namespace shadecheck::reference {
namespace {

using testing::ChapterScene;

const ReferencePixel& pixel_at(const ReferenceImage& image, const glm::dvec2& window) {
  return image.at(static_cast<int>(window.x), static_cast<int>(window.y));
}

TEST(ReferenceEvaluate, LightedCubeShowsThreeFacesWithEquation84Colours) {
  const ChapterScene c = testing::lighted_cube();
  const ReferenceImage image =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 400);
  EXPECT_TRUE(image.messages.empty());

  // Only the front (+z), right (+x) and up (+y) faces face the eye at (3, 3, 7). A hidden face
  // can win a silhouette pixel only on a depth near-tie (llvmpipe draws the same pixel).
  std::set<std::uint32_t> faces;
  std::map<long, int> colours;
  for (const ReferencePixel& p : image.pixels) {
    if (!p.covered || (p.flags & kDepthNearTie) != 0) continue;
    faces.insert(image.triangles[static_cast<std::size_t>(p.triangle)].source / 2);
    ++colours[std::lround(p.rgba.r * 1e9)];
  }
  EXPECT_EQ(faces, (std::set<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(colours.size(), 3u);

  const double len = std::sqrt(25.25);  // |(0.5, 3, 4)|
  const ReferencePixel& front = pixel_at(image, testing::window_of(c, {0.0, 0.0, 1.0}));
  const ReferencePixel& right = pixel_at(image, testing::window_of(c, {1.0, 0.0, 0.0}));
  const ReferencePixel& up = pixel_at(image, testing::window_of(c, {0.0, 1.0, 0.0}));
  ASSERT_TRUE(front.covered && right.covered && up.covered);
  EXPECT_NEAR(front.rgba.r, 4.0 / len, 1e-15);  // max(dot(L, (0, 0, 1)), 0)
  EXPECT_NEAR(right.rgba.r, 0.5 / len, 1e-15);
  EXPECT_NEAR(up.rgba.r, 3.0 / len, 1e-15);
  for (const ReferencePixel* p : {&front, &right, &up}) {
    EXPECT_EQ(p->rgba.g, 0.0);
    EXPECT_EQ(p->rgba.b, 0.0);
    EXPECT_DOUBLE_EQ(p->rgba.a, 1.0);  // interpolated with weights summing to 1 within rounding
  }
  // The background keeps the clear colour.
  EXPECT_FALSE(image.at(0, 0).covered);
  EXPECT_EQ(image.at(0, 0).rgba, glm::dvec4(0.0, 0.0, 0.0, 1.0));
}

TEST(ReferenceEvaluate, VertexOutputsAreMeasurableApartFromRasterisation) {
  const ChapterScene c = testing::lighted_cube(true);
  const ReferenceImage image =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  ASSERT_EQ(image.vertices.size(), 24u);
  const double len = std::sqrt(25.25);
  EXPECT_NEAR(image.vertices[0].color.r, 4.0 / len + 0.2, 1e-15);  // front face, with ambient
  EXPECT_NEAR(image.vertices[20].color.r, 0.2, 1e-15);             // back face: ambient only
  EXPECT_EQ(image.vertices[0].normal, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_GT(image.vertices[0].clip.w, 0.0);
}

TEST(ReferenceEvaluate, PrecisionModelsDifferOnlyInTheLastBits) {
  const ChapterScene c = testing::point_lighted_sphere(true);
  const ReferenceImage exact =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const ReferenceImage fp32 =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Fp32));
  const ReferenceImage fp16 =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Fp16));
  ASSERT_EQ(exact.covered_count(), fp32.covered_count());
  ASSERT_EQ(exact.covered_count(), fp16.covered_count());
  EXPECT_GT(exact.covered_count(), 40000u);
  double d32 = 0.0, d16 = 0.0;
  for (std::size_t i = 0; i < exact.pixels.size(); ++i) {
    ASSERT_EQ(exact.pixels[i].covered, fp16.pixels[i].covered);
    d32 = std::max(d32, std::fabs(exact.pixels[i].rgba.r - fp32.pixels[i].rgba.r));
    d16 = std::max(d16, std::fabs(exact.pixels[i].rgba.r - fp16.pixels[i].rgba.r));
  }
  EXPECT_GT(d32, 0.0);
  EXPECT_LT(d32, 1e-5);
  EXPECT_GT(d16, 1e-4);
  EXPECT_LT(d16, 2e-2);
}

TEST(ReferenceEvaluate, PerFragmentLightingDiffersFromPerVertexOnTheSphere) {
  // Figure 8.19: per-vertex (Gouraud) shading of a point-lit sphere differs from per-fragment.
  const ChapterScene v = testing::point_lighted_sphere(false);
  const ChapterScene f = testing::point_lighted_sphere(true);
  const ReferenceImage a =
      evaluate(v.scene, v.mesh, v.host, evaluation_options(PrecisionModel::Exact));
  const ReferenceImage b =
      evaluate(f.scene, f.mesh, f.host, evaluation_options(PrecisionModel::Exact));
  double largest = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    largest = std::max(largest, std::fabs(a.pixels[i].rgba.r - b.pixels[i].rgba.r));
  EXPECT_GT(largest, 0.02);
  // At the vertex nearest the light both agree: the colour there is the vertex's own.
  const ReferencePixel& centre = b.at(200, 200);
  ASSERT_TRUE(centre.covered);
  EXPECT_GT(centre.rgba.r, 0.2);
  EXPECT_LE(centre.rgba.r, 1.0 + 1e-12);
}

TEST(ReferenceEvaluate, FlipRowsKeepsWindowAddressing) {
  const ChapterScene c = testing::lighted_cube();
  ReferenceImage image =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const glm::dvec2 front = testing::window_of(c, {0.0, 0.0, 1.0});
  const ReferencePixel before = pixel_at(image, front);
  const ReferencePixel bottom_left = image.pixels.front();
  flip_rows(image);
  EXPECT_EQ(image.rows, RowOrder::TopDown);
  EXPECT_EQ(pixel_at(image, front).rgba, before.rgba);
  EXPECT_EQ(image.pixels[static_cast<std::size_t>(399) * 400].rgba,
            bottom_left.rgba);  // first of the last row
  flip_rows(image);
  EXPECT_EQ(image.rows, RowOrder::BottomUp);
}

TEST(ReferenceEvaluate, SoftpipeCoverageDiffersOnlyAtEdges) {
  const ChapterScene c = testing::lighted_cube();
  EvaluationOptions o = evaluation_options(PrecisionModel::Exact);
  const ReferenceImage llvmpipe = evaluate(c.scene, c.mesh, c.host, o);
  o.raster = softpipe_rasterizer(400, 400);
  const ReferenceImage softpipe = evaluate(c.scene, c.mesh, c.host, o);
  const auto a = static_cast<long>(llvmpipe.covered_count()),
             b = static_cast<long>(softpipe.covered_count());
  EXPECT_LT(std::labs(a - b), 400);  // a pixel or so along the outline at most
}

TEST(ReferenceEvaluate, SceneHelpersGiveTheSameFrame) {
  // evaluate(scene, mesh, options) takes its matrices from scene/'s helpers; they must be the
  // chapter's (the ones built here with glm directly).
  ChapterScene c = testing::point_lighted_cube(true);
  c.scene.model_transforms.push_back(
      {scene::Transform::Kind::Rotate, glm::dvec3(0.0, 1.0, 0.0), 90.0});
  const ReferenceImage a =
      evaluate(c.scene, c.mesh, c.host, evaluation_options(PrecisionModel::Exact));
  const ReferenceImage b = evaluate(c.scene, c.mesh, evaluation_options(PrecisionModel::Exact));
  ASSERT_EQ(a.covered_count(), b.covered_count());
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    ASSERT_NEAR(a.pixels[i].rgba.r, b.pixels[i].rgba.r, 1e-12);
}

}  // namespace
}  // namespace shadecheck::reference
