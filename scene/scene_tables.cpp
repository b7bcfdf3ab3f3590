// The table list, and the tables that describe the program, its geometry and its canvas.
#include "scene/scene_tables.h"

#include <array>
#include <system_error>
#include <variant>

#include <fmt/format.h>

#include "report/file_kind.h"

namespace shadecheck::scene::detail {

namespace {

using Keys = std::string_view;
constexpr std::array<Keys, 3> kProgramKeys{"name", "vertex", "fragment"};
constexpr std::array<Keys, 5> kGeometryKeys{"shape", "half_size", "divisions", "file", "normals"};
constexpr std::array<Keys, 5> kMaterialKeys{"color", "source", "specular_color", "shininess",
                                            "emissive"};
constexpr std::array<Keys, 9> kLightKeys{"kind",        "color",       "direction",
                                         "normalize",   "position",    "attenuation",
                                         "inner_angle", "outer_angle", "edge"};
constexpr std::array<Keys, 1> kAmbientKeys{"color"};
constexpr std::array<Keys, 2> kModelKeys{"steps", "singular"};
constexpr std::array<Keys, 3> kViewKeys{"eye", "center", "up"};
constexpr std::array<Keys, 3> kProjectionKeys{"fovy", "near", "far"};
constexpr std::array<Keys, 4> kCanvasKeys{"width", "height", "clear_color", "nothing_drawn"};
constexpr std::array<Keys, 1> kRasterizationKeys{"cull_face"};
constexpr std::array<Keys, 6> kLightingKeys{
    "evaluation", "normal_matrix", "normalize", "normal_matrix_form", "specular", "specular_gated"};
constexpr std::array<Keys, 3> kAnimationKeys{"axis", "degrees_per_second", "angle"};
constexpr std::array<Keys, 2> kMeshKeys{"normal_scale", "normalize_normals"};
constexpr std::array<Keys, 13> kTextureKeys{
    "source",       "file",   "flip_y", "width",  "height", "squares",         "first_color",
    "second_color", "filter", "wrap_s", "wrap_t", "unit",   "coordinate_scale"};
constexpr std::array<Keys, 4> kUniformKeys{"light_color", "light_direction", "light_position",
                                           "ambient_light"};

// [light] and [[lights]] are each optional; check_lighting_terms asks for one of them.
constexpr std::array<TableSpec, 18> kTables{{
    {"program", true, kProgramKeys, false, read_program},
    {"geometry", true, kGeometryKeys, false, read_geometry},
    {"material", true, kMaterialKeys, false, read_material},
    {"texture", false, kTextureKeys, false, read_texture},
    {"light", false, kLightKeys, false, read_light},
    {"lights", false, kLightKeys, false, read_lights_entry, true, kMaxLights},
    {"ambient", false, kAmbientKeys, false, read_ambient},
    {"model", false, kModelKeys, false, read_model},
    {"view", true, kViewKeys, false, read_view},
    {"projection", true, kProjectionKeys, false, read_projection},
    {"canvas", true, kCanvasKeys, false, read_canvas},
    {"rasterization", false, kRasterizationKeys, false, read_rasterization},
    {"lighting", true, kLightingKeys, false, read_lighting},
    {"animation", false, kAnimationKeys, false, read_animation},
    {"mesh", false, kMeshKeys, false, read_mesh},
    // After [light] and [ambient]: it overrides them. Open: any other key names a uniform.
    {"uniforms", false, kUniformKeys, true, read_uniforms},
    {"bindings", false, {}, true, read_bindings},
    {"provenance", false, {}, true, read_provenance},
}};

// The largest sphere whose (divisions+1)^2 vertices 16-bit indices still reach, as the
// samples draw with gl.UNSIGNED_SHORT.
constexpr int kMaxIndexableDivisions = 255;

// Resolves a shader path against the scene's folder and reports it when no such file exists or
// it is not a regular file (a FIFO, a device), which the check would not read.
void read_shader(TableReader& table, std::string_view key, std::filesystem::path& out) {
  const auto name = table.string(key, Need::Required);
  if (!name) return;
  if (name->empty()) {
    table.error(key, "scene-invalid-value", "expected a shader file name, got an empty string");
    return;
  }
  out = (table.context().directory / *name).lexically_normal();
  std::error_code ec;
  const auto status = std::filesystem::status(out, ec);
  if (!std::filesystem::exists(status)) {
    table.error(key, "scene-shader-not-found",
                fmt::format("shader file '{}' not found (looked for {})", *name, out.string()));
  } else if (!std::filesystem::is_regular_file(status)) {
    table.error(key, "scene-shader-not-found",
                fmt::format("shader file '{}' {}", *name, not_regular_file_reason(status)));
  }
}

}  // namespace

std::span<const TableSpec> table_specs() { return kTables; }

void check_color(TableReader& table, std::string_view key, std::span<const double> components) {
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (components[i] >= 0.0 && components[i] <= 1.0) continue;
    table.error(
        key, "scene-out-of-range",
        fmt::format("component {} must be in 0..1, got {}", i, format_number(components[i])));
  }
}

void read_program(TableReader& table, Scene& scene) {
  if (const auto name = table.string("name", Need::Optional)) {
    if (name->empty())
      table.error("name", "scene-invalid-value", "expected a program name, got an empty string");
    else
      scene.name = *name;
  }
  read_shader(table, "vertex", scene.vertex_shader);
  read_shader(table, "fragment", scene.fragment_shader);
}

// [geometry] shape = "mesh": the file is read here, so that a missing, malformed or oversized
// one, or one without what the model needs, is reported at the key that names it.
void read_mesh_geometry(TableReader& table, Scene& scene) {
  scene.geometry.shape = Shape::Mesh;
  table.inapplicable("half_size",
                     "only a cube has a half size (a mesh is drawn as the file has it)");
  table.inapplicable("divisions", "only a sphere has divisions");
  static constexpr std::array<std::string_view, 3> kNormals{"file", "smooth", "flat"};
  if (const auto normals = table.choice("normals", Need::Optional, kNormals))
    scene.geometry.normals = static_cast<MeshNormals>(*normals);
  const auto name = table.string("file", Need::Required);
  if (!name) return;
  if (name->empty()) {
    table.error("file", "scene-invalid-value", "expected a mesh file name, got an empty string");
    return;
  }
  scene.geometry.file = (table.context().directory / *name).lexically_normal();
  auto read = read_mesh_file(scene.geometry.file, scene.geometry.normals);
  if (auto* problem = std::get_if<std::string>(&read)) {
    table.error("file", "scene-mesh-file", fmt::format("mesh file '{}' {}", *name, *problem));
    return;
  }
  scene.geometry.file_mesh = std::make_shared<const Mesh>(std::move(std::get<Mesh>(read)));
}

void read_geometry(TableReader& table, Scene& scene) {
  static constexpr std::array<std::string_view, 3> kShapes{"cube", "sphere", "mesh"};
  const auto shape = table.choice("shape", Need::Required, kShapes);
  if (!shape) return;  // which keys apply depends on the shape
  if (*shape == 2) return read_mesh_geometry(table, scene);
  table.inapplicable("file", "only a mesh is read from a file");
  table.inapplicable("normals", "only a mesh read from a file chooses its normals");
  if (*shape == 0) {
    scene.geometry.shape = Shape::Cube;
    table.inapplicable("divisions", "only a sphere has divisions");
    if (const auto half = table.number("half_size", Need::Optional)) {
      if (*half > 0.0)
        scene.geometry.half_size = *half;
      else
        table.error("half_size", "scene-out-of-range",
                    fmt::format("must be greater than 0, got {}", format_number(*half)));
    }
    return;
  }
  scene.geometry.shape = Shape::Sphere;
  table.inapplicable("half_size", "only a cube has a half size (the sphere has radius 1)");
  const auto divisions = table.integer("divisions", Need::Optional);
  if (!divisions) return;
  if (*divisions < 3 || *divisions > 1024) {
    table.error("divisions", "scene-out-of-range",
                fmt::format("must be in 3..1024, got {}", *divisions));
  } else if (*divisions > kMaxIndexableDivisions) {
    table.error(
        "divisions", "scene-out-of-range",
        fmt::format(
            "{} divisions make {} vertices, more than 16-bit indices reach (at most {} divisions)",
            *divisions, (*divisions + 1) * (*divisions + 1), kMaxIndexableDivisions));
  } else {
    scene.geometry.divisions = static_cast<int>(*divisions);
  }
}

void read_material(TableReader& table, Scene& scene) {
  if (const auto color = table.vec4("color", Need::Required)) {
    check_color(table, "color", std::array{color->r, color->g, color->b, color->a});
    scene.base_color = *color;
  }
  static constexpr std::array<std::string_view, 4> kSources{"attribute", "shader", "uniform",
                                                            "texture"};
  if (const auto source = table.choice("source", Need::Optional, kSources))
    scene.base_color_source = static_cast<BaseColorSource>(*source);
  if (const auto specular = table.vec3("specular_color", Need::Optional)) {
    check_color(table, "specular_color", std::array{specular->r, specular->g, specular->b});
    scene.material.specular_color = *specular;
  }
  if (const auto emissive = table.vec3("emissive", Need::Optional)) {
    check_color(table, "emissive", std::array{emissive->r, emissive->g, emissive->b});
    scene.material.emissive = *emissive;
  }
  // pow(x, 0) is 1, and pow(x, 1e4) of any x short of 1 is below fp32's smallest normal: past
  // that, a larger exponent changes no pixel.
  if (const auto shininess = table.number("shininess", Need::Optional)) {
    if (*shininess >= 0.0 && *shininess <= 1e4)
      scene.material.shininess = *shininess;
    else
      table.error("shininess", "scene-out-of-range",
                  fmt::format("must be in 0..1e4, got {}", format_number(*shininess)));
  }
}

void read_canvas(TableReader& table, Scene& scene) {
  const auto read_size = [&](std::string_view key, int& out) {
    const auto size = table.integer(key, Need::Required);
    if (!size) return;
    if (*size < 1 || *size > 4096) {
      table.error(key, "scene-out-of-range", fmt::format("must be in 1..4096, got {}", *size));
      return;
    }
    out = static_cast<int>(*size);
  };
  read_size("width", scene.width);
  read_size("height", scene.height);
  if (const auto clear = table.vec4("clear_color", Need::Optional)) {
    check_color(table, "clear_color", std::array{clear->r, clear->g, clear->b, clear->a});
    scene.clear_color = *clear;
  }
  if (const auto nothing = table.boolean("nothing_drawn", Need::Optional))
    scene.nothing_drawn = *nothing;
}

void read_rasterization(TableReader& table, Scene& scene) {
  static constexpr std::array<std::string_view, 3> kFaces{"none", "back", "front"};
  static constexpr std::array<CullFace, 3> kCull{CullFace::None, CullFace::Back, CullFace::Front};
  if (const auto face = table.choice("cull_face", Need::Optional, kFaces))
    scene.cull_face = kCull[*face];
}

void read_lighting(TableReader& table, Scene& scene) {
  static constexpr std::array<std::string_view, 2> kEvaluations{"per-vertex", "per-fragment"};
  if (const auto evaluation = table.choice("evaluation", Need::Required, kEvaluations)) {
    scene.model.evaluation = *evaluation == 0 ? Evaluation::PerVertex : Evaluation::PerFragment;
  }
  const auto normal_matrix = table.boolean("normal_matrix", Need::Required);
  if (normal_matrix) scene.model.uses_normal_matrix = *normal_matrix;
  // Which normalize the program's shaders call: GLSL's built-in, or the extremes study's robust
  // one.
  static constexpr std::array<std::string_view, 2> kNormalizes{"builtin", "robust"};
  if (const auto normalize = table.choice("normalize", Need::Optional, kNormalizes)) {
    scene.model.robust_normalize = *normalize == 1;
  }
  // How the host computes u_NormalMatrix: the chapter's inverse transpose, or the cofactor form
  // that stays finite for a singular model matrix (the extremes catalogue's host-side change).
  static constexpr std::array<std::string_view, 2> kForms{"inverse-transpose", "cofactor"};
  if (normal_matrix && !*normal_matrix) {
    table.inapplicable("normal_matrix_form",
                       "the program uses no normal matrix (normal_matrix = false)");
  } else if (const auto form = table.choice("normal_matrix_form", Need::Optional, kForms)) {
    scene.model.normal_matrix_form =
        *form == 1 ? NormalMatrixForm::Cofactor : NormalMatrixForm::InverseTranspose;
  }
  static constexpr std::array<std::string_view, 3> kSpeculars{"none", "phong", "blinn-phong"};
  static constexpr std::array<Specular, 3> kSpecular{Specular::None, Specular::Phong,
                                                     Specular::BlinnPhong};
  if (const auto specular = table.choice("specular", Need::Optional, kSpeculars))
    scene.model.specular = kSpecular[*specular];
  if (scene.model.specular == Specular::None)
    table.inapplicable("specular_gated", "the program adds no specular term ([lighting] specular)");
  else if (const auto gated = table.boolean("specular_gated", Need::Optional))
    scene.model.specular_gated = *gated;
}

}  // namespace shadecheck::scene::detail
