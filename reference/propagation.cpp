#include "reference/propagation.h"

#include <cmath>

namespace shadecheck::reference::detail {

using B = BoundedValue;

Propagation::Propagation(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
                         const ReferenceImage& image, const ToleranceOptions& options, SourceMask mask)
    : mesh_(mesh), image_(image), roundings_(options.interpolation_roundings) {
  const ArithmeticBounds vs = stage_arithmetic(options.vertex);
  const ArithmeticBounds fs = stage_arithmetic(options.fragment);
  const bool any_rounding = vs.unit_roundoff > 0 || vs.absolute_floor > 0 || fs.unit_roundoff > 0 ||
                            fs.absolute_floor > 0;
  vertex_ = vs;
  fragment_ = fs;
  if (!mask.has(ErrorSource::VertexArithmetic)) vertex_.unit_roundoff = vertex_.absolute_floor = 0.0;
  if (!mask.has(ErrorSource::FragmentArithmetic)) fragment_.unit_roundoff = fragment_.absolute_floor = 0.0;
  // A stage coarser than fp32 rounds what enters it once more.
  const double vertex_extra = vs.unit_roundoff > kU32 ? vs.unit_roundoff : 0.0;
  const double fragment_extra = fs.unit_roundoff > kU32 ? fs.unit_roundoff : 0.0;
  const bool inputs = mask.has(ErrorSource::Inputs) && any_rounding;
  upload_vertex_u_ = inputs ? kU32 + vertex_extra : 0.0;
  upload_fragment_u_ = inputs ? kU32 + fragment_extra : 0.0;
  attribute_vertex_u_ = inputs ? vertex_extra : 0.0;
  interpolation_u_ = mask.has(ErrorSource::Interpolation) && any_rounding ? kU32 : 0.0;
  read_u_ = mask.has(ErrorSource::FragmentArithmetic) ? fragment_extra : 0.0;
  framebuffer_u_ = mask.has(ErrorSource::Framebuffer) && any_rounding ? kU32 : 0.0;

  // An input below the stage's smallest guaranteed magnitude may be flushed to zero (Mesa
  // flushes fp32 denormals; highp guarantees magnitudes down to 2^-62 only): all of it is error.
  // Only the extremes catalogue's scenes have such inputs (1e-40 normals).
  vertex_smallest_ = inputs ? vs.absolute_floor : 0.0;
  fragment_smallest_ = inputs ? fs.absolute_floor : 0.0;
  const auto vp = detail::program<B>(scene, host, [this](double x) {
    return B(x, upload_vertex_u_ * std::fabs(x) + flushable(x, vertex_smallest_), &vertex_);
  });
  fragment_program_ = detail::program<B>(scene, host, [this](double x) {
    return B(x, upload_fragment_u_ * std::fabs(x) + flushable(x, fragment_smallest_), &fragment_);
  });
  auto attribute = [this](const glm::dvec4& v) {
    auto a = [this](double x) {
      return B(x, attribute_vertex_u_ * std::fabs(x) + flushable(x, vertex_smallest_), &vertex_);
    };
    return Vec4<B>{a(v.x), a(v.y), a(v.z), a(v.w)};
  };
  varyings_.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec4 position(glm::dvec3(mesh.positions[i]), 1.0);
    const glm::dvec4 normal(glm::dvec3(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f)), 1.0);
    varyings_[i] = detail::vertex_stage(vp, attribute(position), attribute(normal),
                                        attribute(detail::base_color_of(scene, mesh, i)));
  }
}

glm::dvec4 Propagation::pixel(int x, int y) const {
  const ReferencePixel& p = image_.at(x, y);
  if (!p.covered || p.triangle < 0) return glm::dvec4(0.0);
  const RasterTriangle& tri = image_.triangles[static_cast<std::size_t>(p.triangle)];
  const double cx = x + 0.5, cy = y + 0.5;
  return bound_at(tri, Rasterizer::weights_at(tri, cx, cy), cx, cy);
}

glm::dvec4 Propagation::bound_at(const RasterTriangle& tri, const FragmentWeights& w, double cx, double cy) const {
  // Interpolation factors of this pixel: q_i A_i / D and their sum (see tolerance.h).
  double d = 0.0;
  std::array<double, 3> f{};
  for (std::size_t i = 0; i < 3; ++i) d += static_cast<double>(tri.v[i].inv_w) * w.linear[i];
  double f_sum = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::dvec3& l = tri.lambda[i];
    const double a = std::fabs(l.x) + std::fabs(l.y * cx) + std::fabs(l.z * cy);
    f[i] = static_cast<double>(tri.v[i].inv_w) * a / std::fabs(d);
    f_sum += f[i];
  }
  const std::size_t first = 3 * static_cast<std::size_t>(tri.source);
  const detail::Varyings<B>* v[3] = {&varyings_[mesh_.indices[first]], &varyings_[mesh_.indices[first + 1]],
                                     &varyings_[mesh_.indices[first + 2]]};
  auto interpolate = [&](auto pick) {
    double value = 0.0, propagated = 0.0, sum_abs = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const B& vk = pick(*v[k]);
      value += w.source[k] * vk.value();
      propagated += std::fabs(w.source[k]) * vk.error();
      sum_abs += std::fabs(w.source[k] * vk.value());
    }
    double arithmetic = 0.0;
    if (interpolation_u_ > 0.0) {
      double terms = 0.0;
      for (std::size_t i = 0; i < 3; ++i) {
        double s = pick(*v[i]).value();  // the drawn triangle's vertex value
        if (tri.clipped) {
          s = 0.0;
          for (std::size_t k = 0; k < 3; ++k) s += tri.v[i].weights[k] * pick(*v[k]).value();
        }
        terms += f[i] * std::fabs(s);
      }
      arithmetic = interpolation_u_ * (roundings_ * (terms + std::fabs(value) * f_sum) + 5.0 * std::fabs(value));
      if (tri.clipped) arithmetic += 4.0 * interpolation_u_ * sum_abs;
    }
    return B::converted(B(value, propagated + arithmetic, nullptr), read_u_,
                        read_u_ > 0.0 ? fragment_.absolute_floor : 0.0, &fragment_);
  };
  detail::Varyings<B> in;
  in.color = {interpolate([](const detail::Varyings<B>& s) { return s.color.x; }),
              interpolate([](const detail::Varyings<B>& s) { return s.color.y; }),
              interpolate([](const detail::Varyings<B>& s) { return s.color.z; }),
              interpolate([](const detail::Varyings<B>& s) { return s.color.w; })};
  if (fragment_program_.per_fragment) {
    in.world_position = {interpolate([](const detail::Varyings<B>& s) { return s.world_position.x; }),
                         interpolate([](const detail::Varyings<B>& s) { return s.world_position.y; }),
                         interpolate([](const detail::Varyings<B>& s) { return s.world_position.z; })};
    in.normal = {interpolate([](const detail::Varyings<B>& s) { return s.normal.x; }),
                 interpolate([](const detail::Varyings<B>& s) { return s.normal.y; }),
                 interpolate([](const detail::Varyings<B>& s) { return s.normal.z; })};
  }
  const Vec4<B> out = detail::fragment_stage(fragment_program_, in);
  auto store = [this](const B& c) { return c.error() + framebuffer_u_ * c.magnitude(); };
  return {store(out.x), store(out.y), store(out.z), store(out.w)};
}

std::vector<VertexTolerance> captured_bounds(const std::vector<Varyings<B>>& varyings) {
  auto captured = [](const B& v) { return v.error() + kU32 * v.magnitude(); };
  std::vector<VertexTolerance> out;
  out.reserve(varyings.size());
  for (const auto& v : varyings) {
    VertexTolerance t;
    t.color = {captured(v.color.x), captured(v.color.y), captured(v.color.z), captured(v.color.w)};
    t.world_position = {captured(v.world_position.x), captured(v.world_position.y), captured(v.world_position.z)};
    t.normal = {captured(v.normal.x), captured(v.normal.y), captured(v.normal.z)};
    out.push_back(t);
  }
  return out;
}

}  // namespace shadecheck::reference::detail
