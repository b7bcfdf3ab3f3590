#include "check/plan.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "reference/lighting.h"
#include "scene/mesh.h"
#include "validator/tokens.h"

namespace shadecheck::check {

namespace {

using runner::UniformValue;
using validator::Storage;

// GLSL ES 1.00 section 3.4: after '#line N' the next line is line N.
constexpr std::string_view kLineAfterDirective = "1";

std::optional<runner::MeshStream> stream_for(const std::string& semantic) {
  if (semantic == "position") return runner::MeshStream::Position;
  if (semantic == "normal") return runner::MeshStream::Normal;
  if (semantic == "color") return runner::MeshStream::Color;
  return std::nullopt;
}

// A matrix the host computed in double, uploaded as float (Float32Array) in the declared shape.
UniformValue matrix_value(const glm::dmat4& m, const std::string& type) {
  if (type == "mat3") return UniformValue::of(glm::mat3(glm::dmat3(m)));
  return UniformValue::of(glm::mat4(m));
}

UniformValue colour_value(const glm::dvec3& v, const std::string& type) {
  if (type == "vec4") return UniformValue::of(glm::vec4(glm::dvec4(v, 1.0)));
  return UniformValue::of(glm::vec3(v));
}

// The value a semantic stands for in this scene, or an explanation of why there is none.
std::optional<UniformValue> uniform_for(const scene::Scene& s, const std::string& semantic,
                                        const std::string& type, std::string& why_not) {
  const glm::dmat4 model = scene::model_matrix(s);
  if (semantic == "mvp_matrix")
    return matrix_value(scene::projection_matrix(s) * scene::view_matrix(s) * model, type);
  if (semantic == "model_matrix") return matrix_value(model, type);
  // In the form the scene's host computes it (the inverse transpose, or the cofactor form), with
  // the very function the reference evaluates, so both sides start from the same matrix.
  if (semantic == "normal_matrix")
    return matrix_value(reference::normal_matrix_in_form(model, s.model.normal_matrix_form), type);
  if (semantic == "light_color") return colour_value(s.light.color, type);
  if (semantic == "light_direction") {
    if (s.light.kind != scene::LightKind::Directional) {
      why_not = "the scene's light is a point light";
      return std::nullopt;
    }
    return colour_value(scene::uploaded_light_direction(s), type);
  }
  if (semantic == "light_position") {
    if (s.light.kind != scene::LightKind::Point) {
      why_not = "the scene's light is directional";
      return std::nullopt;
    }
    return colour_value(s.light.position, type);
  }
  if (semantic == "ambient_light") {
    if (!s.light.ambient) {
      why_not = "the scene has no [ambient] table";
      return std::nullopt;
    }
    return colour_value(*s.light.ambient, type);
  }
  why_not = fmt::format("'{}' is not a uniform semantic", semantic);
  return std::nullopt;
}

// WebGL compiles a shader without #version as GLSL ES 1.00. A desktop driver given one
// compiles GLSL 1.10 instead, which ignores precision qualifiers (and leaves GL_ES undefined),
// so the version is made explicit; #line keeps the driver's line numbers the file's.
std::string as_es100(std::string source) {
  for (const auto& t : validator::tokenize(source)) {
    if (t.kind == validator::Token::Kind::Comment) continue;
    if (t.kind == validator::Token::Kind::Hash) {
      const auto rest = std::string_view(source).substr(t.offset + 1, 16);
      if (rest.find("version") != std::string_view::npos) return source;
    }
    break;
  }
  return "#version 100\n#line " + std::string(kLineAfterDirective) + "\n" + source;
}

}  // namespace

scene::Mesh scene_mesh(const scene::Scene& s) {
  const glm::vec4 colour(s.base_color);
  scene::Mesh mesh;
  if (s.geometry.shape == scene::Shape::Mesh && s.geometry.file_mesh) {
    mesh = *s.geometry.file_mesh;
    mesh.colors.assign(mesh.positions.size(), colour);
  } else if (s.geometry.shape == scene::Shape::Sphere) {
    mesh = scene::make_sphere(s.geometry.divisions, colour);
  } else {
    mesh = scene::make_cube(static_cast<float>(s.geometry.half_size), colour);
  }
  scene::apply_mesh_options(s, mesh);  // [mesh]: the normals the scene asks for
  return mesh;
}

double default_draw_timeout(const runner::DrawRequest& request) {
  const double megapixels =
      static_cast<double>(request.width) * static_cast<double>(request.height) / 1e6;
  const double million_vertices = static_cast<double>(request.mesh.positions.size()) / 1e6;
  const double seconds = kBaseTimeoutSeconds + kTimeoutSecondsPerMegapixel * megapixels +
                         kTimeoutSecondsPerMillionVertices * million_vertices;
  return std::ceil(seconds * 10.0) / 10.0;  // a tenth of a second, as the message shows it
}

void set_draw_timeout(runner::DrawRequest& request, double given_seconds) {
  if (given_seconds > 0.0) {
    request.timeout_seconds = given_seconds;
    request.timeout_note = "the limit --timeout set; raise it with --timeout SECONDS";
    return;
  }
  request.timeout_seconds = default_draw_timeout(request);
  const double pixels = static_cast<double>(request.width) * static_cast<double>(request.height);
  request.timeout_note = fmt::format(
      "the default limit for {} pixels and {} vertices; raise it with --timeout SECONDS",
      pixels >= 1e6 ? fmt::format("{:.1f} million", pixels / 1e6)
                    : fmt::format("{}", static_cast<long long>(pixels)),
      request.mesh.positions.size());
}

std::optional<ProgramPlan> plan_program(const scene::Scene& s,
                                        const validator::ProgramInterface& interface,
                                        std::string vertex_source, std::string fragment_source,
                                        Diagnostics& diags) {
  ProgramPlan plan{s, interface, {}};
  auto& r = plan.request;
  r.vertex_source = as_es100(std::move(vertex_source));
  r.fragment_source = as_es100(std::move(fragment_source));
  r.vertex_file = s.vertex_shader.string();
  r.fragment_file = s.fragment_shader.string();
  r.mesh = scene_mesh(s);
  r.width = s.width;
  r.height = s.height;
  r.clear_color = {static_cast<float>(s.clear_color.r), static_cast<float>(s.clear_color.g),
                   static_cast<float>(s.clear_color.b), static_cast<float>(s.clear_color.a)};
  r.cull_face = s.cull_face;
  const std::string file = s.path.string();
  bool ok = true;
  std::set<std::string> used_semantics;
  for (const auto& pv : interface.variables) {
    const auto& v = pv.variable;
    const bool used = pv.used_in_vertex || pv.used_in_fragment;
    if (v.storage == Storage::Varying) {
      if (pv.in_vertex && pv.used_in_fragment) r.captured_varyings.push_back(v.name);
      continue;
    }
    if (!used) continue;
    const auto binding = s.bindings.find(v.name);
    if (binding == s.bindings.end()) {
      diags.error(
          file, 0, 0, "bind-missing",
          fmt::format(
              "the program uses {} '{}' but the scene binds nothing to it (add it to [bindings])",
              to_string(v.storage), v.name));
      ok = false;
      continue;
    }
    used_semantics.insert(binding->second);
    if (v.storage == Storage::Attribute) {
      if (auto stream = stream_for(binding->second)) {
        r.attributes[v.name] = *stream;
      } else {
        diags.error(file, 0, 0, "bind-missing",
                    fmt::format("attribute '{}' is bound to '{}', which is not a vertex stream",
                                v.name, binding->second));
        ok = false;
      }
      continue;
    }
    std::string why_not;
    if (auto value = uniform_for(s, binding->second, v.type, why_not)) {
      r.uniforms[v.name] = *value;
    } else {
      diags.error(file, 0, 0, "bind-missing",
                  fmt::format("the program uses uniform '{}' ({}) but {}", v.name, binding->second,
                              why_not));
      ok = false;
    }
  }
  // Scene values the program never reads: worth a word, since the scene and shader disagree.
  if (s.light.ambient && !used_semantics.count("ambient_light")) {
    diags.warning(file, 0, 0, "bind-unused",
                  "the scene sets an ambient light but the program does not use it");
  }
  if (!used_semantics.count("light_color")) {
    if (s.light.color != glm::dvec3(1.0)) {
      diags.warning(file, 0, 0, "bind-unused",
                    "the scene sets a light colour but the program does not use it");
    }
  }
  if (!ok) return std::nullopt;
  return plan;
}

}  // namespace shadecheck::check
