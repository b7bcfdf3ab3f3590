#include "reference/tolerance.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <fmt/format.h>

#include "reference/propagation.h"

namespace shadecheck::reference {

namespace {

using detail::kU32;

ArithmeticBounds model_bounds(PrecisionModel model) {
  ArithmeticBounds a;
  switch (model) {
    case PrecisionModel::Exact:
      break;
    case PrecisionModel::Fp32:
      a.unit_roundoff = kU32;
      a.absolute_floor = 0x1p-126;  // FLT_MIN: flushed denormals
      a.max_finite = FLT_MAX;
      break;
    case PrecisionModel::Fp16:
      a.unit_roundoff = 0x1p-11;
      a.absolute_floor = Half::kMinNormal;
      a.max_finite = Half::kMaxFinite;
      break;
  }
  return a;
}

// GLSL ES 1.00 section 4.5.2's minimum precision, read as dEQP reads it (see tolerance.h).
ArithmeticBounds declared_bounds(DeclaredPrecision declared) {
  ArithmeticBounds a;
  switch (declared) {
    case DeclaredPrecision::Highp:
      a.unit_roundoff = 0x1p-17;
      a.absolute_floor = 0x1p-62;
      a.max_finite = 0x1p62;
      break;
    case DeclaredPrecision::Mediump:
      a.unit_roundoff = 0x1p-11;
      a.absolute_floor = 0x1p-14;
      a.max_finite = 0x1p14;
      break;
    case DeclaredPrecision::Lowp:
      a.unit_roundoff = 0.0;
      a.absolute_floor = 0x1p-9;
      a.max_finite = 2.0;
      break;
  }
  return a;
}

using detail::Propagation;
using detail::SourceMask;

double max_channel(const glm::dvec4& v) { return std::max({v.x, v.y, v.z, v.w}); }

}  // namespace

ToleranceOptions tolerance_options(PrecisionModel model) {
  ToleranceOptions o;
  o.vertex.model = model;
  o.fragment.model = model;
  return o;
}

ArithmeticBounds stage_arithmetic(const StagePrecision& stage) {
  ArithmeticBounds a = model_bounds(stage.model);
  if (stage.declared) {
    const ArithmeticBounds d = declared_bounds(*stage.declared);
    a.unit_roundoff = std::max(a.unit_roundoff, d.unit_roundoff);
    a.absolute_floor = std::max(a.absolute_floor, d.absolute_floor);
    a.max_finite = std::min(a.max_finite, d.max_finite);
  }
  return a;
}

std::string_view to_string(ErrorSource source) {
  switch (source) {
    case ErrorSource::Inputs:
      return "inputs (uniform upload, attribute conversion)";
    case ErrorSource::VertexArithmetic:
      return "vertex arithmetic";
    case ErrorSource::Interpolation:
      return "varying interpolation arithmetic (fp32)";
    case ErrorSource::FragmentArithmetic:
      return "fragment arithmetic (incl. reading varyings)";
    case ErrorSource::Framebuffer:
      return "RGBA32F store";
  }
  return "unknown";
}

ToleranceImage tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                         const HostMatrices& host, const ReferenceImage& image,
                         const ToleranceOptions& options) {
  ToleranceImage out;
  tolerance(scene, mesh, host, image, options, out);
  return out;
}

void tolerance(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
               const ReferenceImage& image, const ToleranceOptions& options, ToleranceImage& out) {
  out.width = image.width;
  out.height = image.height;
  out.rows = image.rows;
  out.max_bound = glm::dvec4(0.0);
  out.worst_pixel = glm::ivec2(-1, -1);
  double worst = -1.0;
  out.bound.assign(image.pixels.size(), glm::dvec4(0.0));
  const Propagation propagation(scene, mesh, host, image, options, SourceMask::all());
  // Propagation::pixel()'s arithmetic, with each triangle's vertices gathered once per run of
  // its pixels instead of at every pixel.
  Propagation::TriangleVaryings gathered;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const ReferencePixel& p = image.at(x, y);
      if (!p.covered) continue;
      glm::dvec4 b(0.0);
      if (p.triangle >= 0) {
        const RasterTriangle& tri = image.triangles[static_cast<std::size_t>(p.triangle)];
        if (gathered.tri != &tri) propagation.gather(tri, gathered);
        const double cx = x + 0.5, cy = y + 0.5;
        b = propagation.bound_at(gathered, Rasterizer::weights_at(tri, cx, cy));
      }
      const int row = image.rows == RowOrder::BottomUp ? y : image.height - 1 - y;
      out.bound[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                static_cast<std::size_t>(x)] = b;
      out.max_bound = glm::max(out.max_bound, b);
      if (max_channel(b) > worst) {
        worst = max_channel(b);
        out.worst_pixel = glm::ivec2(x, y);
      }
    }
  }
}

std::vector<VertexTolerance> vertex_tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                                              const HostMatrices& host, const ReferenceImage& image,
                                              const ToleranceOptions& options) {
  // Transform feedback stores each output as fp32: one more rounding on top of the stage's.
  return detail::captured_bounds(
      Propagation(scene, mesh, host, image, options, SourceMask::all()).varyings());
}

PixelTolerance pixel_tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                               const HostMatrices& host, const ReferenceImage& image,
                               const ToleranceOptions& options, int x, int y) {
  PixelTolerance out;
  out.bound = Propagation(scene, mesh, host, image, options, SourceMask::all()).pixel(x, y);
  double largest = -1.0;
  std::string terms;
  for (std::size_t s = 0; s < kErrorSources; ++s) {
    const auto source = static_cast<ErrorSource>(s);
    out.breakdown.by_source[s] =
        Propagation(scene, mesh, host, image, options, SourceMask::only(source)).pixel(x, y);
    const double m = max_channel(out.breakdown.by_source[s]);
    if (m > largest) {
      largest = m;
      out.breakdown.dominant = source;
    }
    terms += fmt::format("{}{} {:.2e}", s == 0 ? "" : ", ", to_string(source), m);
  }
  out.breakdown.summary =
      fmt::format("bound {:.2e}, dominated by {}; by source: {}", max_channel(out.bound),
                  to_string(out.breakdown.dominant), terms);
  return out;
}

}  // namespace shadecheck::reference
