// The chapter's worked examples of Equations 8.1 to 8.3, and the normal matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/ext/matrix_transform.hpp>

#include "reference/lighting.h"

namespace shadecheck::reference {
namespace {

const Vec3<double> kWhite{1.0, 1.0, 1.0};
const Vec3<double> kRed{1.0, 0.0, 0.0};

Lighting<double> white_directional(double theta_degrees) {
  const double t = theta_degrees * std::numbers::pi / 180.0;
  Lighting<double> lighting;
  LightUniforms<double>& light = lighting.lights.emplace_back();
  light.color = kWhite;
  light.direction = {std::sin(t), 0.0, std::cos(t)};  // theta from the normal (0, 0, 1)
  return lighting;
}

Vec4<double> shade(const Lighting<double>& lighting) {
  return surface_color(lighting, Vec3<double>{0.0, 0.0, 1.0}, Vec3<double>{},
                       Vec4<double>{1.0, 0.0, 0.0, 1.0});
}

TEST(ReferenceLighting, Equation81PerpendicularWhiteOnRedIsRed) {
  const Vec4<double> c = shade(white_directional(0.0));
  EXPECT_DOUBLE_EQ(c.x, 1.0);
  EXPECT_DOUBLE_EQ(c.y, 0.0);
  EXPECT_DOUBLE_EQ(c.z, 0.0);
  EXPECT_DOUBLE_EQ(c.w, 1.0);
}

TEST(ReferenceLighting, Equation81SixtyDegreesIsDarkRed) {
  const Vec4<double> c = shade(white_directional(60.0));
  EXPECT_NEAR(c.x, 0.5, 1e-15);
  EXPECT_EQ(c.y, 0.0);
  EXPECT_EQ(c.z, 0.0);
}

TEST(ReferenceLighting, Equation81NinetyDegreesIsBlack) {
  const Vec4<double> c = shade(white_directional(90.0));
  EXPECT_NEAR(c.x, 0.0, 1e-15);
  EXPECT_EQ(c.y, 0.0);
  EXPECT_EQ(c.z, 0.0);
}

TEST(ReferenceLighting, NegativeDotClampsToZero) {
  EXPECT_EQ(shade(white_directional(120.0)).x, 0.0);
  EXPECT_EQ(shade(white_directional(180.0)).x, 0.0);
  EXPECT_EQ(clamped_cosine(Vec3<double>{0.0, 0.0, -1.0}, Vec3<double>{0.0, 0.0, 1.0}), 0.0);
}

TEST(ReferenceLighting, RedLightOnWhiteEqualsWhiteLightOnRed) {
  const Vec3<double> a = diffuse_reflection(kRed, kWhite, 0.75);
  const Vec3<double> b = diffuse_reflection(kWhite, kRed, 0.75);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

TEST(ReferenceLighting, Equation82AmbientOnRed) {
  const Vec3<double> a = ambient_reflection(Vec3<double>{0.2, 0.2, 0.2}, kRed);
  EXPECT_DOUBLE_EQ(a.x, 0.2);
  EXPECT_EQ(a.y, 0.0);
  EXPECT_EQ(a.z, 0.0);
  // The chapter's second example: a white box in a blue room.
  const Vec3<double> b = ambient_reflection(Vec3<double>{0.0, 0.0, 0.2}, kWhite);
  EXPECT_EQ(b.x, 0.0);
  EXPECT_DOUBLE_EQ(b.z, 0.2);
}

TEST(ReferenceLighting, Equation83AddsDiffuseAndAmbient) {
  Lighting<double> lighting = white_directional(60.0);
  lighting.terms.has_ambient = true;
  lighting.terms.ambient = {0.2, 0.2, 0.2};
  EXPECT_NEAR(shade(lighting).x, 0.7, 1e-15);
  lighting = white_directional(120.0);  // back face: ambient only
  lighting.terms.has_ambient = true;
  lighting.terms.ambient = {0.2, 0.2, 0.2};
  EXPECT_DOUBLE_EQ(shade(lighting).x, 0.2);
}

TEST(ReferenceLighting, PointLightDirectionFollowsPosition) {
  Lighting<double> lighting;
  LightUniforms<double>& light = lighting.lights.emplace_back();
  light.kind = scene::LightKind::Point;
  light.color = kWhite;
  light.position = {0.0, 3.0, 4.0};
  const Vec3<double> l = light_direction_at(light, Vec3<double>{0.0, 0.0, 0.0}, false);
  EXPECT_DOUBLE_EQ(l.y, 0.6);
  EXPECT_DOUBLE_EQ(l.z, 0.8);
  const Vec4<double> c = surface_color(lighting, Vec3<double>{0.0, 0.0, 1.0}, Vec3<double>{},
                                       Vec4<double>{1, 0, 0, 1});
  EXPECT_DOUBLE_EQ(c.x, 0.8);
}

// A white light straight above a white surface, the eye at 45 degrees to the normal: the half
// vector is at 22.5 degrees, the reflection at 45.
Lighting<double> highlight(scene::Specular kind) {
  Lighting<double> lighting;
  LightUniforms<double>& light = lighting.lights.emplace_back();
  light.color = kWhite;
  light.direction = {0.0, 0.0, 1.0};
  lighting.terms.specular = kind;
  lighting.terms.specular_color = kWhite;
  lighting.terms.shininess = 8.0;
  lighting.terms.eye = {10.0, 0.0, 10.0};
  return lighting;
}

TEST(ReferenceLighting, BlinnPhongTakesTheHalfVector) {
  const Vec4<double> c =
      surface_color(highlight(scene::Specular::BlinnPhong), Vec3<double>{0.0, 0.0, 1.0},
                    Vec3<double>{}, Vec4<double>{1.0, 1.0, 1.0, 1.0});
  EXPECT_NEAR(c.x, 1.0 + std::pow(std::cos(std::numbers::pi / 8.0), 8.0), 1e-14);
}

TEST(ReferenceLighting, PhongTakesTheReflection) {
  const Vec4<double> c =
      surface_color(highlight(scene::Specular::Phong), Vec3<double>{0.0, 0.0, 1.0}, Vec3<double>{},
                    Vec4<double>{1.0, 1.0, 1.0, 1.0});
  EXPECT_NEAR(c.x, 1.0 + std::pow(std::cos(std::numbers::pi / 4.0), 8.0), 1e-14);
}

TEST(ReferenceLighting, NoHighlightWhereTheLightDoesNotReach) {
  // The light just below the surface's plane, the eye above it: the half vector still faces
  // the normal, and the gate alone keeps the highlight off.
  Lighting<double> lighting = highlight(scene::Specular::BlinnPhong);
  lighting.lights.front().direction = {-1.0, 0.0, -0.01};
  lighting.terms.eye = {10.0, 0.0, 1.0};
  const Vec3<double> n{0.0, 0.0, 1.0};
  const Vec4<double> white{1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(surface_color(lighting, n, Vec3<double>{}, white).x, 0.0);
  lighting.terms.specular_gated = false;
  EXPECT_GT(surface_color(lighting, n, Vec3<double>{}, white).x, 0.01);
}

TEST(ReferenceLighting, AttenuationDividesByTheDistancePolynomial) {
  Lighting<double> lighting;
  LightUniforms<double>& light = lighting.lights.emplace_back();
  light.kind = scene::LightKind::Point;
  light.color = kWhite;
  light.position = {0.0, 0.0, 2.0};
  light.attenuated = true;
  light.attenuation = {1.0, 0.5, 0.25};  // at d = 2: 1 + 1 + 1
  const Vec4<double> c = surface_color(lighting, Vec3<double>{0.0, 0.0, 1.0}, Vec3<double>{},
                                       Vec4<double>{1.0, 0.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(c.x, 1.0 / 3.0);
}

TEST(ReferenceLighting, LightsAddUp) {
  Lighting<double> lighting = white_directional(60.0);
  lighting.lights.push_back(white_directional(0.0).lights.front());
  lighting.lights.back().color = {0.25, 0.25, 0.25};
  EXPECT_NEAR(shade(lighting).x, 0.75, 1e-15);
}

TEST(ReferenceLighting, NormalMatrixOfNonUniformScaleIsNotTheModelMatrix) {
  // Figure 8.15: scaling by 2 in y changes a 45-degree normal; the inverse transpose keeps it
  // perpendicular to the scaled surface, the model matrix does not.
  const glm::dmat4 model = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 1.0));
  const glm::dmat4 nm = normal_matrix(model);
  const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  const glm::dvec3 transformed = glm::normalize(glm::dvec3(nm * glm::dvec4(n, 0.0)));
  const glm::dvec3 expected = glm::normalize(glm::dvec3(1.0, 0.5, 0.0));
  EXPECT_NEAR(transformed.x, expected.x, 1e-15);
  EXPECT_NEAR(transformed.y, expected.y, 1e-15);
  EXPECT_NEAR(transformed.z, 0.0, 1e-15);
  const glm::dvec3 by_model = glm::normalize(glm::dvec3(model * glm::dvec4(n, 0.0)));
  EXPECT_GT(glm::length(by_model - expected), 0.3);
  // The tangent (1, -1, 0) of the surface maps by the model matrix; the normal stays perpendicular.
  const glm::dvec3 tangent = glm::dvec3(model * glm::dvec4(1.0, -1.0, 0.0, 0.0));
  EXPECT_NEAR(glm::dot(tangent, transformed), 0.0, 1e-15);
}

TEST(ReferenceLighting, NormalMatrixIgnoresTranslation) {
  const glm::dmat4 model = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.9, 0.0)),
                                       glm::radians(90.0), glm::dvec3(0.0, 0.0, 1.0));
  const glm::dmat4 nm = normal_matrix(model);
  // a_Normal has w = 1 in the chapter's programs: the translation must not leak in.
  const glm::dvec4 n = nm * glm::dvec4(1.0, 0.0, 0.0, 1.0);
  EXPECT_NEAR(n.x, 0.0, 1e-15);
  EXPECT_NEAR(n.y, 1.0, 1e-15);
  EXPECT_NEAR(n.z, 0.0, 1e-15);
}

TEST(ReferenceLighting, CofactorIsDeterminantTimesInverseTranspose) {
  glm::dmat4 model = glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
  model = glm::scale(glm::translate(model, glm::dvec3(4.0, -1.0, 2.0)), glm::dvec3(3.0, 0.5, 2.0));
  const glm::dmat4 cof = cofactor_normal_matrix(model);
  const glm::dmat4 expected = glm::determinant(model) * normal_matrix(model);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(cof[c][r], expected[c][r], 1e-12) << c << "," << r;
}

TEST(ReferenceLighting, CofactorStaysUsableWhereInverseTransposeBreaksDown) {
  // Flattened onto the xy-plane: the inverse transpose has no finite value, the cofactor form
  // still gives the flattened surface's normal.
  const glm::dmat4 model = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 3.0, 0.0));
  const glm::dvec4 broken = normal_matrix(model) * glm::dvec4(0.0, 0.0, 1.0, 0.0);
  EXPECT_FALSE(std::isfinite(broken.x) && std::isfinite(broken.y) && std::isfinite(broken.z));
  const glm::dvec3 n = glm::dvec3(cofactor_normal_matrix(model) * glm::dvec4(0.0, 0.0, 1.0, 0.0));
  EXPECT_EQ(n.x, 0.0);
  EXPECT_EQ(n.y, 0.0);
  EXPECT_DOUBLE_EQ(n.z, 6.0);  // det of the xy block
}

TEST(ReferenceLighting, VertexNormalIsNormalised) {
  const Vec3<double> n = vertex_normal<double>(Vec4<double>{2.0, 2.0, 1.0, 1.0}, nullptr);
  EXPECT_NEAR(n.x, 2.0 / 3.0, 1e-15);  // footnote 6: (2, 2, 1) normalises to (2/3, 2/3, 1/3)
  EXPECT_NEAR(n.z, 1.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace shadecheck::reference
