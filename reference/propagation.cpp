#include "reference/propagation.h"

#include <cmath>
#include <limits>

#include "reference/plane_setup.h"

namespace shadecheck::reference::detail {

using B = BoundedValue;

Propagation::Propagation(const scene::Scene& scene, const scene::Mesh& mesh,
                         const HostMatrices& host, const ReferenceImage& image,
                         const ToleranceOptions& options, SourceMask mask)
    : mesh_(mesh), image_(image) {
  const ArithmeticBounds vs = stage_arithmetic(options.vertex);
  const ArithmeticBounds fs = stage_arithmetic(options.fragment);
  const bool any_rounding = vs.unit_roundoff > 0 || vs.absolute_floor > 0 || fs.unit_roundoff > 0 ||
                            fs.absolute_floor > 0;
  vertex_ = vs;
  fragment_ = fs;
  if (!mask.has(ErrorSource::VertexArithmetic))
    vertex_.unit_roundoff = vertex_.absolute_floor = 0.0;
  if (!mask.has(ErrorSource::FragmentArithmetic))
    fragment_.unit_roundoff = fragment_.absolute_floor = 0.0;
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
    const glm::dvec4 normal(glm::dvec3(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f)),
                            1.0);
    const glm::dvec4 tex_coord(detail::tex_coord_of(mesh, i), 0.0, 0.0);
    const Vec4<B> st = attribute(tex_coord);
    varyings_[i] =
        detail::vertex_stage(vp, attribute(position), attribute(normal),
                             attribute(detail::base_color_of(scene, mesh, i)), Vec2<B>{st.x, st.y});
  }
}

glm::dvec4 Propagation::pixel(int x, int y) const {
  const ReferencePixel& p = image_.at(x, y);
  if (!p.covered || p.triangle < 0) return glm::dvec4(0.0);
  const RasterTriangle& tri = image_.triangles[static_cast<std::size_t>(p.triangle)];
  const double cx = x + 0.5, cy = y + 0.5;
  return bound_at(tri, Rasterizer::weights_at(tri, cx, cy));
}

glm::dvec4 Propagation::bound_at(const RasterTriangle& tri, const FragmentWeights& w) const {
  TriangleVaryings t;
  gather(tri, t);
  return bound_at(t, w);
}

void Propagation::gather(const RasterTriangle& tri, TriangleVaryings& out) const {
  out.tri = &tri;
  out.components = !fragment_program_.per_fragment        ? 4
                   : fragment_program_.texture != nullptr ? TriangleVaryings::kComponents
                                                          : 10;
  const std::size_t first = 3 * static_cast<std::size_t>(tri.source);
  const detail::Varyings<B>* v[3] = {&varyings_[mesh_.indices[first]],
                                     &varyings_[mesh_.indices[first + 1]],
                                     &varyings_[mesh_.indices[first + 2]]};
  for (std::size_t k = 0; k < 3; ++k) {
    const B* c[TriangleVaryings::kComponents] = {
        &v[k]->color.x,          &v[k]->color.y,          &v[k]->color.z,
        &v[k]->color.w,          &v[k]->world_position.x, &v[k]->world_position.y,
        &v[k]->world_position.z, &v[k]->normal.x,         &v[k]->normal.y,
        &v[k]->normal.z,         &v[k]->tex_coord.x,      &v[k]->tex_coord.y};
    for (std::size_t j = 0; j < out.components; ++j) {
      out.value[k][j] = c[j]->value();
      out.error[k][j] = c[j]->error();
    }
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < out.components; ++j) {
      double s = out.value[i][j];  // the drawn triangle's vertex value
      if (tri.clipped) {
        s = 0.0;
        for (std::size_t k = 0; k < 3; ++k) s += tri.v[i].weights[k] * out.value[k][j];
      }
      out.drawn[i][j] = s;
    }
  out.plane_error.fill(PlaneError{});
  out.w_plane_error = PlaneError{};
  if (interpolation_u_ == 0.0) return;
  for (std::size_t j = 0; j < out.components; ++j)
    out.plane_error[j] =
        plane_evaluation_error(tri, {out.drawn[0][j], out.drawn[1][j], out.drawn[2][j]}, true);
  out.w_plane_error = plane_evaluation_error(
      tri,
      {static_cast<double>(tri.v[0].inv_w), static_cast<double>(tri.v[1].inv_w),
       static_cast<double>(tri.v[2].inv_w)},
      false);
}

inline void Propagation::read_two(const TriangleVaryings& t, std::size_t first,
                                  const FragmentWeights& w, double abs_q, double weight_sum,
                                  Lanes& value, Lanes& error) const {
  // The interpolation (see tolerance.h): the weighted vertex values, their propagated errors and
  // the arithmetic of Mesa's plane evaluation.
  const ReadAndStore k = read_and_store();
  Lanes vertex_value[3], vertex_error[3];
  double source_abs[3];
  value = Lanes{};
  for (std::size_t i = 0; i < 3; ++i) {
    vertex_value[i] = load_lanes(t.value[i].data() + first);
    vertex_error[i] = load_lanes(t.error[i].data() + first);
    source_abs[i] = std::fabs(w.source[i]);
    value += w.source[i] * vertex_value[i];
  }
  Lanes arithmetic{};
  if (interpolation_u_ > 0.0)
    for (std::size_t lane = 0; lane < 2; ++lane)
      arithmetic[lane] =
          perspective_interpolation_error(std::fabs(value[lane]), abs_q, weight_sum,
                                          t.plane_error[first + lane], t.w_plane_error, kU32);
  error = k.read(abs(value), k.interpolated(source_abs, vertex_value, vertex_error, arithmetic,
                                            t.tri->clipped));
}

glm::dvec4 Propagation::bound_at(const TriangleVaryings& t, const FragmentWeights& w) const {
  // The fragment's 1/w, as the backend's 1/w plane gives it, and its sum of |lambda_k|.
  double q = 0.0, weight_sum = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    q += static_cast<double>(t.tri->v[i].inv_w) * w.linear[i];
    weight_sum += std::fabs(w.linear[i]);
  }
  Lanes value[TriangleVaryings::kComponents / 2], error[TriangleVaryings::kComponents / 2];
  for (std::size_t pair = 0; 2 * pair < t.components; ++pair)
    read_two(t, 2 * pair, w, std::fabs(q), weight_sum, value[pair], error[pair]);
  if (!fragment_program_.per_fragment) {  // the fragment stage passes v_Color through to the store
    const ReadAndStore k = read_and_store();
    Lanes stored[2];
    for (std::size_t pair = 0; pair < 2; ++pair)
      stored[pair] = k.stored(abs(value[pair]), error[pair]);
    return {stored[0][0], stored[0][1], stored[1][0], stored[1][1]};
  }
  auto in = [&](std::size_t j) { return B(value[j / 2][j % 2], error[j / 2][j % 2], &fragment_); };
  detail::Varyings<B> v;
  v.color = {in(0), in(1), in(2), in(3)};
  v.world_position = {in(4), in(5), in(6)};
  v.normal = {in(7), in(8), in(9)};
  if (t.components > 10) v.tex_coord = {in(10), in(11)};
  const Vec4<B> out = detail::fragment_stage(fragment_program_, v);
  const ReadAndStore k = read_and_store();
  auto store = [&k](const B& c) { return k.stored(std::fabs(c.value()), c.error()); };
  return {store(out.x), store(out.y), store(out.z), store(out.w)};
}

std::vector<VertexTolerance> captured_bounds(const std::vector<Varyings<B>>& varyings) {
  auto captured = [](const B& v) { return v.error() + kU32 * v.magnitude(); };
  std::vector<VertexTolerance> out;
  out.reserve(varyings.size());
  for (const auto& v : varyings) {
    VertexTolerance t;
    t.color = {captured(v.color.x), captured(v.color.y), captured(v.color.z), captured(v.color.w)};
    t.world_position = {captured(v.world_position.x), captured(v.world_position.y),
                        captured(v.world_position.z)};
    t.normal = {captured(v.normal.x), captured(v.normal.y), captured(v.normal.z)};
    out.push_back(t);
  }
  return out;
}

}  // namespace shadecheck::reference::detail
