// The values the host uploads, checked once the whole scene is read: each is a float on the GPU
// (Float32Array), so a finite double in the file can still arrive as infinity. Such a uniform
// would make every pixel's bound unbounded for a reason that is the host's, not the shader's;
// it is refused at the key it comes from. [uniforms] values are uploaded as written on purpose,
// so the uniforms they set are not checked here.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/gtc/matrix_inverse.hpp>

#include "scene/scene_tables.h"

namespace shadecheck::scene::detail {

namespace {

constexpr double kFloatMax = std::numeric_limits<float>::max();

bool overridden(const Scene& scene, std::string_view uniform) {
  return std::find(scene.uniform_overrides.begin(), scene.uniform_overrides.end(), uniform) !=
         scene.uniform_overrides.end();
}

// Whether every entry of m is finite once converted to float, as the host uploads it.
template <class M>
bool finite_in_float(const M& m) {
  for (int c = 0; c < M::length(); ++c) {
    for (int r = 0; r < m[c].length(); ++r) {
      if (!std::isfinite(static_cast<float>(m[c][r]))) return false;
    }
  }
  return true;
}

// A vector uploaded as written: each component must be within float's range.
void check_vector(TableReader& table, std::string_view key, const glm::dvec3& v,
                  std::string_view uniform) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(v[i]) <= kFloatMax) continue;
    table.error(
        key, "scene-out-of-range",
        fmt::format(
            "component {} is {}, beyond float's largest value ({:.7g}): the host uploads the {} "
            "uniform as float, which would make it infinite",
            i, format_number(v[i]), kFloatMax, uniform));
    return;
  }
}

// The model matrix is uploaded as float: the first step from which it is no longer finite there.
void check_model(const toml::table& document, const Scene& scene, const ReadContext& ctx) {
  const toml::table* model_table = document["model"].as_table();
  const toml::array* steps = model_table ? (*model_table)["steps"].as_array() : nullptr;
  Scene partial = scene;
  partial.animation.reset();
  for (std::size_t i = 0; i < scene.model_transforms.size(); ++i) {
    partial.model_transforms.assign(scene.model_transforms.begin(),
                                    scene.model_transforms.begin() + i + 1);
    if (finite_in_float(model_matrix(partial))) continue;
    const toml::node* step = steps && i < steps->size() ? steps->get(i) : nullptr;
    ctx.error(step ? location_of(step->source()) : Location{}, "scene-out-of-range",
              fmt::format("model.steps[{}]: with this step the model matrix is beyond float's "
                          "range (largest {:.7g}); "
                          "the host uploads it as float, where it would not be finite",
                          i, kFloatMax));
    return;
  }
}

}  // namespace

void check_uploaded_values(const toml::table& document, const Scene& scene,
                           const ReadContext& ctx) {
  const auto check_light = [&](const toml::table& from, std::string path, const Light& light) {
    TableReader table(from, std::move(path), ctx);
    if (light.kind != LightKind::Point && !overridden(scene, "light_direction"))
      check_vector(table, "direction", uploaded_light_direction(light), "light direction");
    if (light.kind != LightKind::Directional && !overridden(scene, "light_position"))
      check_vector(table, "position", light.position, "light position");
  };
  if (const toml::table* light = document["light"].as_table())
    check_light(*light, "light", scene.lights.front());
  if (const toml::array* lights = document["lights"].as_array())
    for (std::size_t i = 0; i < lights->size() && i < scene.lights.size(); ++i)
      if (const toml::table* light = lights->get(i)->as_table())
        check_light(*light, fmt::format("lights[{}]", i), scene.lights[i]);
  const glm::dmat4 model = model_matrix(scene);
  if (!finite_in_float(model)) return check_model(document, scene, ctx);
  if (!scene.allow_singular_model &&
      scene.model.normal_matrix_form == NormalMatrixForm::InverseTranspose &&
      !finite_in_float(glm::inverseTranspose(glm::dmat3(model)))) {
    ctx.error(
        location_of(document["model"].node() ? document["model"].node()->source()
                                             : toml::source_region{}),
        "scene-out-of-range",
        fmt::format(
            "model: the normal matrix (the model matrix's inverse transpose) is beyond float's "
            "range "
            "(largest {:.7g}): a scale factor is too small for the host to upload it as float",
            kFloatMax));
    return;
  }
  const glm::dmat4 mvp = projection_matrix(scene) * view_matrix(scene) * model;
  if (!finite_in_float(mvp)) {
    const toml::node* view = document["view"].node();
    ctx.error(
        view ? location_of(view->source()) : Location{}, "scene-out-of-range",
        fmt::format(
            "view: the model-view-projection matrix is beyond float's range (largest {:.7g}), or "
            "not "
            "a number: the host uploads it as float, where it would not be finite; bring the eye, "
            "centre and model within float's range",
            kFloatMax));
  }
}

}  // namespace shadecheck::scene::detail
