#include "extremes/census.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "check/compare.h"
#include "extremes/host_change.h"

namespace shadecheck::extremes {

namespace {

using Rgba = glm::dvec4;

bool finite(const Rgba& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}
bool has_nan(const Rgba& v) {
  return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z) || std::isnan(v.w);
}
double max_abs_difference(const Rgba& a, const Rgba& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::fabs(a[c] - b[c]));
  return d;
}

// A frame's pixel, or nothing where the clear's sentinel alpha says nothing was drawn.
std::optional<Rgba> drawn(const runner::FrameResult& frame, int x, int y) {
  const auto p = frame.pixel(x, y);
  if (p[3] == check::kCoverageSentinelAlpha) return std::nullopt;
  return Rgba(p[0], p[1], p[2], p[3]);
}
std::optional<Rgba> drawn(const reference::ReferenceImage& image, int x, int y) {
  const auto& p = image.at(x, y);
  if (!p.covered) return std::nullopt;
  return p.rgba;
}

template <class Image>
ErrorFigures figures(const Image& observed, const reference::ReferenceImage& stable) {
  ErrorFigures f;
  double sum = 0.0;
  for (int y = 0; y < stable.height; ++y) {
    for (int x = 0; x < stable.width; ++x) {
      const auto o = drawn(observed, x, y);
      const auto s = drawn(stable, x, y);
      if (!o || !s) continue;  // coverage is the census's business
      if (!finite(*s)) {
        ++f.no_value;
        continue;
      }
      ++f.compared;
      if (!finite(*o)) {
        ++f.nonfinite;
        continue;
      }
      const double d = max_abs_difference(*o, *s);
      if (d > kVisibleDifference) ++f.visibly_different;
      f.max_abs_error = std::max(f.max_abs_error, d);
      sum += d;
    }
  }
  const std::size_t finite_pairs = f.compared - f.nonfinite;
  f.mean_abs_error = finite_pairs ? sum / static_cast<double>(finite_pairs) : 0.0;
  return f;
}

// depth_ambiguous_pixels' flags.
constexpr unsigned char kFragmentTie = 1;  // two fragments within the spec's depth resolution
constexpr unsigned char kAtDepthLimit =
    2;  // a fragment within it of the clear value or the near plane

bool unstable_at(const ReferenceStability& s, int x, int y) {
  if (s.unstable_mask.empty() || x >= s.width || y >= s.height) return false;
  return s.unstable_mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) +
                         static_cast<std::size_t>(x)] != 0;
}

}  // namespace

std::vector<unsigned char> depth_ambiguous_pixels(const reference::ReferenceImage& exact,
                                                  const scene::Mesh& mesh,
                                                  reference::RasterizerOptions raster) {
  raster.width = exact.width;
  raster.height = exact.height;
  raster.depth_tie_epsilon = kSpecDepthResolution;
  std::vector<glm::vec4> clip;
  clip.reserve(exact.vertices.size());
  for (const auto& v : exact.vertices) clip.emplace_back(v.clip);
  reference::Rasterizer rasterizer(raster);
  rasterizer.draw(clip, mesh.indices);
  std::vector<unsigned char> mask(rasterizer.pixels(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const reference::PixelHit h = rasterizer.hit(i);
    const bool tie = (h.flags & reference::kDepthNearTie) != 0;
    // Every fragment failed GL_LESS against the clear, or the winner is within a step of 1 or 0.
    const bool at_clear =
        h.fragments > 0 && (h.triangle < 0 || h.depth >= 1.0 - kSpecDepthResolution);
    const bool at_near = h.triangle >= 0 && h.depth <= kSpecDepthResolution;
    mask[i] = static_cast<unsigned char>((tie ? kFragmentTie : 0) |
                                         (at_clear || at_near ? kAtDepthLimit : 0));
  }
  return mask;
}

PixelCensus take_census(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                        const reference::ToleranceImage& bounds,
                        const ReferenceStability& stability,
                        const std::vector<unsigned char>& depth_ambiguous) {
  PixelCensus c;
  double worst_ratio = -1.0;
  for (int y = 0; y < exact.height; ++y) {
    for (int x = 0; x < exact.width; ++x) {
      const auto b = drawn(frame, x, y);
      const auto& ref = exact.at(x, y);
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(exact.width) +
                             static_cast<std::size_t>(x);
      const unsigned char depth = at < depth_ambiguous.size() ? depth_ambiguous[at] : 0;
      const bool tie = depth != 0;
      if (b.has_value() != ref.covered) {
        // Whether a fragment that close to the clear value or the near plane survives is not the
        // spec's to say; a tie between two fragments cannot take coverage away, so it is no excuse.
        if ((depth & kAtDepthLimit) != 0) {
          ++c.depth_tie;
          ++c.undefined_differing;
          continue;
        }
        if (c.coverage_mismatches++ == 0) {
          c.mismatch_x = x;
          c.mismatch_y = y;
          c.mismatch_backend_covered = b.has_value();
        }
        continue;
      }
      if (!b) continue;
      ++c.compared;
      const Rgba& e = ref.rgba;
      const Rgba& t = bounds.at(x, y);
      const bool b_finite = finite(*b), e_finite = finite(e);
      if (has_nan(*b))
        ++c.nan;
      else if (!b_finite)
        ++c.inf;
      for (int ch = 0; ch < 3; ++ch) {
        if ((*b)[ch] > 1.0) {
          ++c.above_one;
          break;
        }
      }
      for (int ch = 0; ch < 3; ++ch) {
        if ((*b)[ch] < 0.0) {
          ++c.below_zero;
          break;
        }
      }
      const double err = b_finite && e_finite ? max_abs_difference(*b, e)
                                              : std::numeric_limits<double>::infinity();
      if (b_finite && e_finite) c.max_error = std::max(c.max_error, err);
      bool beyond = !b_finite;
      for (int ch = 0; ch < 4 && !beyond; ++ch) beyond = !(std::fabs((*b)[ch] - e[ch]) <= t[ch]);
      bool vacuous = false;
      for (int ch = 0; ch < 4; ++ch) vacuous = vacuous || !(t[ch] < kVacuousBound);
      bool undefined = true;
      if (!e_finite) {
        ++c.no_value;
        if (b_finite) ++c.no_value_backend_finite;
      } else if (unstable_at(stability, x, y))
        ++c.unstable;
      else if (vacuous)
        ++c.vacuous_bound;
      else if (beyond && tie)
        ++c.depth_tie;  // a tie only matters where the winner's colour differs
      else
        undefined = false;
      if (undefined) {
        if (!b_finite || !e_finite || err > kVisibleDifference) ++c.undefined_differing;
        continue;
      }
      ++c.defined;
      c.max_error_defined = std::max(c.max_error_defined, err);
      for (int ch = 0; ch < 4; ++ch) c.max_bound_defined = std::max(c.max_bound_defined, t[ch]);
      if (!beyond) continue;
      ++c.beyond_bound;
      for (int ch = 0; ch < 4; ++ch) {
        const double d = std::fabs((*b)[ch] - e[ch]);
        const double ratio =
            std::isnan(d) ? std::numeric_limits<double>::infinity() : d / std::max(t[ch], 1e-30);
        if (ratio > worst_ratio) {
          worst_ratio = ratio;
          c.worst = {x, y, ch, (*b)[ch], e[ch], t[ch]};
        }
      }
    }
  }
  return c;
}

ErrorFigures error_figures(const runner::FrameResult& frame,
                           const reference::ReferenceImage& stable) {
  return figures(frame, stable);
}
ErrorFigures error_figures(const reference::ReferenceImage& model,
                           const reference::ReferenceImage& stable) {
  return figures(model, stable);
}

std::vector<float> error_image(const runner::FrameResult& frame,
                               const reference::ReferenceImage& exact) {
  std::vector<float> err(
      static_cast<std::size_t>(exact.width) * static_cast<std::size_t>(exact.height), 0.0F);
  for (int y = 0; y < exact.height; ++y) {
    for (int x = 0; x < exact.width; ++x) {
      const auto b = drawn(frame, x, y);
      const auto& ref = exact.at(x, y);
      float e = 0.0F;
      if (b.has_value() != ref.covered) {
        e = std::numeric_limits<float>::infinity();
      } else if (b) {
        if (!finite(*b) || !finite(ref.rgba)) {
          e = std::numeric_limits<float>::quiet_NaN();
        } else {
          for (int c = 0; c < 3; ++c)
            e = std::max(e, static_cast<float>(std::fabs((*b)[c] - ref.rgba[c])));
        }
      }
      err[static_cast<std::size_t>(y) * static_cast<std::size_t>(exact.width) +
          static_cast<std::size_t>(x)] = e;
    }
  }
  return err;
}

ReferenceStability reference_stability(const check::ProgramPlan& plan) {
  const scene::Scene& s = plan.scene;
  const scene::Mesh& mesh = plan.request.mesh;
  auto exact_options = reference::evaluation_options(reference::PrecisionModel::Exact);
  exact_options.raster = reference::llvmpipe_rasterizer(s.width, s.height);
  exact_options.raster.cull_face = s.cull_face;
  const scene::Scene stable = with_cofactor_normal_matrix(s);
  const auto e = reference::evaluate(s, mesh, exact_options);
  const auto st = reference::evaluate(stable, mesh, exact_options);
  const auto moved = reference::evaluate(camera_relative(stable), mesh, exact_options);

  ReferenceStability r;
  r.width = s.width;
  r.height = s.height;
  r.unstable_mask.assign(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height), 0);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const auto a = drawn(e, x, y), b = drawn(st, x, y), c = drawn(moved, x, y);
      if (!a || !b || !c) continue;  // an fp32 gl_Position rounded apart; not the lighting's doing
      ++r.compared;
      if (!finite(*a)) ++r.exact_nonfinite;
      if (!finite(*b)) ++r.stable_nonfinite;
      bool unstable = finite(*a) != finite(*b) || finite(*b) != finite(*c);
      if (finite(*a) && finite(*b)) {
        const double d = max_abs_difference(*a, *b);
        r.max_form_difference = std::max(r.max_form_difference, d);
        unstable = unstable || d > kReferenceAgreement;
      }
      if (finite(*b) && finite(*c)) {
        const double d = max_abs_difference(*b, *c);
        r.max_frame_difference = std::max(r.max_frame_difference, d);
        unstable = unstable || d > kReferenceAgreement;
      }
      if (!unstable) continue;
      ++r.unstable;
      r.unstable_mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) +
                      static_cast<std::size_t>(x)] = 1;
    }
  }
  auto model_options = reference::evaluation_options(reference::PrecisionModel::Fp32);
  model_options.raster = exact_options.raster;
  r.fp32_drift = figures(reference::evaluate(stable, mesh, model_options), st);
  model_options.fragment_precision = reference::PrecisionModel::Fp16;  // llvmpipe's mediump
  r.fp16_drift = figures(reference::evaluate(stable, mesh, model_options), st);
  return r;
}

}  // namespace shadecheck::extremes
