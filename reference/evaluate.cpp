#include "reference/evaluate.h"

#include <type_traits>

#include "reference/coverage_band.h"
#include "reference/stage_inputs.h"
#include "reference/stages.h"

namespace shadecheck::reference {

EvaluationOptions evaluation_options(PrecisionModel model, int subpixel_bits) {
  EvaluationOptions o;
  o.vertex_precision = model;
  o.fragment_precision = model;
  o.raster.subpixel_bits = subpixel_bits;
  return o;
}

std::size_t ReferenceImage::covered_count() const {
  std::size_t n = 0;
  for (const ReferencePixel& p : pixels) n += p.covered ? 1 : 0;
  return n;
}

std::optional<FragmentWeights> ReferenceImage::weights(int x, int y) const {
  const ReferencePixel& p = at(x, y);
  if (!p.covered || p.triangle < 0) return std::nullopt;
  return Rasterizer::weights_at(triangles[static_cast<std::size_t>(p.triangle)], x + 0.5, y + 0.5);
}

void flip_rows(ReferenceImage& image) {
  flip_rows(std::span<ReferencePixel>(image.pixels), image.width, image.height);
  image.rows = image.rows == RowOrder::BottomUp ? RowOrder::TopDown : RowOrder::BottomUp;
}

namespace {

using detail::attribute;
using detail::interpolate;
using detail::upload;

template <class TV, class TF>
void evaluate_in(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
                 const EvaluationOptions& options, Rasterizer& raster, ReferenceImage& image) {
  image.rows = RowOrder::BottomUp;
  image.width = scene.width;
  image.height = scene.height;
  image.vertex_precision = options.vertex_precision;
  image.fragment_precision = options.fragment_precision;

  // Vertex stage, once per vertex.
  const detail::Program<TV> vp =
      detail::program<TV>(scene, host, [](double x) { return upload<TV>(x); });
  const Mat4<float> mvp = to_mat4<float>(host.mvp());
  std::vector<glm::vec4> clip(mesh.positions.size());
  std::vector<detail::Varyings<TV>> varyings(mesh.positions.size());
  image.vertices.resize(mesh.positions.size());
  image.position_errors.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec4 position(glm::dvec3(mesh.positions[i]), 1.0);
    const glm::dvec4 normal(glm::dvec3(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f)),
                            1.0);
    const Vec4<float> c = mvp * attribute<float>(position);
    clip[i] = glm::vec4(c.x, c.y, c.z, c.w);
    image.position_errors[i] = clip_position_error(mvp, attribute<float>(position));
    varyings[i] = detail::vertex_stage(vp, attribute<TV>(position), attribute<TV>(normal),
                                       attribute<TV>(detail::base_color_of(scene, mesh, i)),
                                       attribute<TV>(detail::tex_coord_of(mesh, i)));
    VertexOutput& out = image.vertices[i];
    out.clip = glm::dvec4(clip[i]);
    out.color = to_dvec4(varyings[i].color);
    out.world_position = to_dvec3(varyings[i].world_position);
    out.normal = to_dvec3(varyings[i].normal);
  }

  // Coverage and depth for every triangle before any shading.
  RasterizerOptions ro = options.raster;
  ro.width = scene.width;
  ro.height = scene.height;
  raster.reset(ro);
  raster.draw(clip, mesh.indices, 1, image.position_errors);
  for (const auto& [pixel, triangle] : options.winners) raster.set_winner(pixel, triangle);

  // Fragment stage, only for the pixels that won the depth test.
  const detail::Program<TF> fp =
      detail::program<TF>(scene, host, [](double x) { return upload<TF>(x); });
  const bool to_fp32 = options.fragment_precision != PrecisionModel::Exact;
  image.pixels.resize(static_cast<std::size_t>(image.width) *
                      static_cast<std::size_t>(image.height));  // every pixel is written below
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                             static_cast<std::size_t>(x);
      ReferencePixel& pixel = image.pixels[at];
      const PixelHit hit = raster.hit(at);
      pixel = ReferencePixel{};
      pixel.flags = hit.flags;
      if (hit.triangle < 0) {
        pixel.rgba = scene.clear_color;
        continue;
      }
      const RasterTriangle& tri = raster.triangles()[static_cast<std::size_t>(hit.triangle)];
      const FragmentWeights w = Rasterizer::weights_at(tri, x + 0.5, y + 0.5);
      const std::size_t first = 3 * static_cast<std::size_t>(tri.source);
      const detail::Varyings<TV>& a = varyings[mesh.indices[first]];
      const detail::Varyings<TV>& b = varyings[mesh.indices[first + 1]];
      const detail::Varyings<TV>& c = varyings[mesh.indices[first + 2]];
      detail::Varyings<TF> in;
      in.color = interpolate<TF>(w.source, a.color, b.color, c.color);
      if (vp.per_fragment) {
        in.world_position =
            interpolate<TF>(w.source, a.world_position, b.world_position, c.world_position);
        in.normal = interpolate<TF>(w.source, a.normal, b.normal, c.normal);
        if (fp.texture != nullptr)
          in.tex_coord = interpolate<TF>(w.source, a.tex_coord, b.tex_coord, c.tex_coord);
      }
      glm::dvec4 rgba = to_dvec4(detail::fragment_stage(fp, in));
      if (to_fp32) rgba = glm::dvec4(glm::vec4(rgba));  // the RGBA32F store
      pixel.covered = true;
      pixel.rgba = rgba;
      pixel.triangle = hit.triangle;
    }
  }
  image.triangles = raster.triangles();
  image.messages = raster.messages();
}

template <class TV>
void dispatch_fragment(const scene::Scene& s, const scene::Mesh& m, const HostMatrices& h,
                       const EvaluationOptions& o, Rasterizer& r, ReferenceImage& image) {
  switch (o.fragment_precision) {
    case PrecisionModel::Exact:
      return evaluate_in<TV, double>(s, m, h, o, r, image);
    case PrecisionModel::Fp32:
      return evaluate_in<TV, float>(s, m, h, o, r, image);
    case PrecisionModel::Fp16:
      return evaluate_in<TV, Half>(s, m, h, o, r, image);
  }
}

void dispatch(const scene::Scene& s, const scene::Mesh& m, const HostMatrices& h,
              const EvaluationOptions& o, Rasterizer& r, ReferenceImage& image) {
  switch (o.vertex_precision) {
    case PrecisionModel::Exact:
      return dispatch_fragment<double>(s, m, h, o, r, image);
    case PrecisionModel::Fp32:
      return dispatch_fragment<float>(s, m, h, o, r, image);
    case PrecisionModel::Fp16:
      return dispatch_fragment<Half>(s, m, h, o, r, image);
  }
}

}  // namespace

ReferenceImage evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                        const HostMatrices& host, const EvaluationOptions& options) {
  Rasterizer raster(options.raster);
  ReferenceImage image;
  dispatch(scene, mesh, host, options, raster, image);
  return image;
}

Evaluator::Evaluator() : raster_(RasterizerOptions{}) {}

const ReferenceImage& Evaluator::evaluate(const scene::Scene& scene, const scene::Mesh& mesh,
                                          const HostMatrices& host,
                                          const EvaluationOptions& options) {
  dispatch(scene, mesh, host, options, raster_, image_);
  return image_;
}

}  // namespace shadecheck::reference
