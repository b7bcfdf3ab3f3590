#include "reference/analytic_sphere.h"

#include <cmath>

#include "reference/stages.h"

namespace shadecheck::reference {

namespace {

// The point where the ray from `from` to `to` (object space) first meets the unit sphere, as a
// fraction t of the way (0 at the near plane, 1 at the far one); negative when it misses or the
// hit is outside the frustum's depth.
double first_hit(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 d = to - from;
  const double a = glm::dot(d, d);
  const double b = glm::dot(from, d);  // half the linear coefficient
  const double c = glm::dot(from, from) - 1.0;
  const double discriminant = b * b - a * c;
  if (a <= 0.0 || discriminant < 0.0) return -1.0;
  const double root = std::sqrt(discriminant);
  // The nearer root without cancellation (b < 0 when the sphere is ahead), then the farther.
  const double q = b <= 0.0 ? -b + root : -b - root;
  double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 >= 0.0 && t0 <= 1.0) return t0;
  if (t1 >= 0.0 && t1 <= 1.0) return t1;  // the near plane cuts the sphere: its inside shows
  return -1.0;
}

glm::dvec3 unproject(const glm::dmat4& inverse_mvp, double x_ndc, double y_ndc, double z_ndc) {
  const glm::dvec4 p = inverse_mvp * glm::dvec4(x_ndc, y_ndc, z_ndc, 1.0);
  return glm::dvec3(p) / p.w;
}

}  // namespace

ReferenceImage analytic_sphere(const scene::Scene& scene, const HostMatrices& host, int width,
                               int height) {
  ReferenceImage image;
  image.width = width;
  image.height = height;
  image.rows = RowOrder::BottomUp;
  image.vertex_precision = PrecisionModel::Exact;
  image.fragment_precision = PrecisionModel::Exact;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));

  // The per-fragment program in double, whatever the scene's own evaluation: this is the answer
  // both of the chapter's programs approximate.
  scene::Scene lit = scene;
  lit.model.evaluation = scene::Evaluation::PerFragment;
  const detail::Program<double> program =
      detail::program<double>(lit, host, [](double x) { return x; });
  const glm::dvec4 base = scene.base_color;
  const Vec4<double> a_color{base.x, base.y, base.z, base.w};
  const glm::dmat4 inverse_mvp = glm::inverse(host.mvp());

  for (int y = 0; y < height; ++y) {
    const double y_ndc = 2.0 * (y + 0.5) / height - 1.0;
    for (int x = 0; x < width; ++x) {
      const double x_ndc = 2.0 * (x + 0.5) / width - 1.0;
      ReferencePixel& pixel =
          image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                       static_cast<std::size_t>(x)];
      pixel.rgba = scene.clear_color;
      const glm::dvec3 near = unproject(inverse_mvp, x_ndc, y_ndc, -1.0);
      const glm::dvec3 far = unproject(inverse_mvp, x_ndc, y_ndc, 1.0);
      const double t = first_hit(near, far);
      if (t < 0.0) continue;
      const glm::dvec3 hit = near + t * (far - near);
      // On the unit sphere the position is the normal; both enter as the attributes would.
      const Vec4<double> p{hit.x, hit.y, hit.z, 1.0};
      const detail::Varyings<double> v = detail::vertex_stage(program, p, p, a_color);
      pixel.rgba = to_dvec4(detail::fragment_stage(program, v));
      pixel.covered = true;
    }
  }
  return image;
}

}  // namespace shadecheck::reference
