#include "check/diagnosis.h"

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace shadecheck::check {

namespace {

// A lighting model a broken program might compute instead, named as a person would say it, and
// whether the scene's model can make that mistake at all.
struct Variant {
  const char* description;
  bool (*applies)(const scene::Scene&);
  void (*apply)(scene::Scene&);
};

bool per_fragment(const scene::Scene& s) {
  return s.model.evaluation == scene::Evaluation::PerFragment;
}

bool attenuated(const scene::Scene& s) {
  return std::any_of(s.lights.begin(), s.lights.end(),
                     [](const scene::Light& l) { return l.attenuation.has_value(); });
}

bool textured(const scene::Scene& s) {
  return s.base_color_source == scene::BaseColorSource::Texture && s.texture && s.texture->image;
}

// The scene's texture with each texel moved to `to(i, j)` of an image of the same size.
template <class To>
void move_texels(scene::Scene& s, To&& to) {
  const scene::TextureImage& image = *s.texture->image;
  scene::TextureImage moved = image;
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i) {
      const auto [ti, tj] = to(i, j);
      const std::size_t from = (static_cast<std::size_t>(j) * image.width + i) * 4;
      const std::size_t at = (static_cast<std::size_t>(tj) * image.width + ti) * 4;
      std::copy_n(image.rgba.begin() + static_cast<std::ptrdiff_t>(from), 4,
                  moved.rgba.begin() + static_cast<std::ptrdiff_t>(at));
    }
  }
  s.texture->image = std::make_shared<const scene::TextureImage>(std::move(moved));
}

const Variant kVariants[] = {
    {"the clamp at 0 dropped (dot(L, N) not passed through max(..., 0.0))",
     [](const scene::Scene& s) { return s.model.clamp_cosine; },
     [](scene::Scene& s) { s.model.clamp_cosine = false; }},
    {"the ambient term lost (Equation 8.2 missing from the sum of Equation 8.3)",
     [](const scene::Scene& s) { return s.ambient.has_value(); },
     [](scene::Scene& s) { s.ambient.reset(); }},
    {"the normal matrix skipped (normals used untransformed)",
     [](const scene::Scene& s) { return s.model.uses_normal_matrix; },
     [](scene::Scene& s) { s.model.uses_normal_matrix = false; }},
    {"the light direction flipped",
     [](const scene::Scene& s) {
       return s.lights.size() == 1 && s.lights.front().kind == scene::LightKind::Directional;
     },
     [](scene::Scene& s) { s.lights.front().direction = -s.lights.front().direction; }},
    {"the last light left out (a light loop one short)",
     [](const scene::Scene& s) { return s.lights.size() > 1; },
     [](scene::Scene& s) { s.lights.pop_back(); }},
    {"the specular term added where the diffuse term is zero (not gated by dot(N, L) > 0)",
     [](const scene::Scene& s) {
       return s.model.specular != scene::Specular::None && s.model.specular_gated;
     },
     [](scene::Scene& s) { s.model.specular_gated = false; }},
    {"the specular term missing",
     [](const scene::Scene& s) { return s.model.specular != scene::Specular::None; },
     [](scene::Scene& s) { s.model.specular = scene::Specular::None; }},
    {"Phong's reflection vector in place of Blinn-Phong's half vector",
     [](const scene::Scene& s) { return s.model.specular == scene::Specular::BlinnPhong; },
     [](scene::Scene& s) { s.model.specular = scene::Specular::Phong; }},
    {"the attenuation applied twice", attenuated,
     [](scene::Scene& s) { s.model.attenuation_twice = true; }},
    {"the texture read upside down (t flipped)", textured,
     [](scene::Scene& s) {
       const int h = s.texture->image->height;
       move_texels(s, [h](int i, int j) { return std::pair(i, h - 1 - j); });
     }},
    {"the texture coordinates' s and t swapped",
     [](const scene::Scene& s) {
       return textured(s) && s.texture->image->width == s.texture->image->height;
     },
     [](scene::Scene& s) { move_texels(s, [](int i, int j) { return std::pair(j, i); }); }},
    {"normalize forgotten on the interpolated normal",
     [](const scene::Scene& s) { return per_fragment(s) && s.model.normalize_interpolated_normal; },
     [](scene::Scene& s) { s.model.normalize_interpolated_normal = false; }},
};

}  // namespace

std::optional<std::string> name_fits(std::vector<ModelFit> fits) {
  if (fits.empty()) return std::nullopt;
  std::stable_sort(fits.begin(), fits.end(),
                   [](const ModelFit& a, const ModelFit& b) { return a.beyond < b.beyond; });
  // Two models fit about equally when the second leaves at most half as many pixels again
  // beyond the bound as the first (and a handful more): the image cannot tell them apart.
  if (fits.size() >= 2 && fits[1].beyond <= fits[0].beyond + fits[0].beyond / 2 + 4)
    return fmt::format("{} or with {}, which fit about equally ({} and {} pixels beyond the bound)",
                       fits[0].description, fits[1].description, fits[0].beyond, fits[1].beyond);
  return fits[0].description;
}

std::optional<std::string> diagnose(const ProgramPlan& plan, const runner::FrameResult& frame,
                                    const reference::EvaluationOptions& exact_options,
                                    const reference::ToleranceImage& bounds) {
  std::vector<ModelFit> fits;
  for (const auto& v : kVariants) {
    if (!v.applies(plan.scene)) continue;
    scene::Scene variant = plan.scene;
    v.apply(variant);
    const auto host = reference::host_matrices(variant);
    const auto image = reference::evaluate(variant, plan.request.mesh, host, exact_options);
    const Comparison c = compare_frame(frame, image, image, bounds, per_fragment(plan.scene));
    // A variant explains the image when nearly every pixel it predicts is within bound.
    if (c.coverage_mismatches == 0 && c.pixels.beyond_bound * 100 <= c.pixels_compared)
      fits.push_back({v.description, c.pixels.beyond_bound});
  }
  return name_fits(std::move(fits));
}

}  // namespace shadecheck::check
