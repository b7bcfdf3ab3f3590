#include "check/plan.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "check/host_uniforms.h"
#include "reference/lighting.h"
#include "scene/mesh.h"
#include "scene/scene_reader.h"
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
  if (semantic == "tex_coord") return runner::MeshStream::TexCoord;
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

// "vec3[2]" -> ("vec3", 2); a type that is not an array -> (it, 0).
std::pair<std::string, int> element_type(const std::string& type) {
  const auto open = type.find('[');
  if (open == std::string::npos || !type.ends_with(']')) return {type, 0};
  return {type.substr(0, open), std::atoi(type.c_str() + open + 1)};
}

// One light's value of a light semantic ("light_color"), as a uniform of `element` type, or why
// it has none.
std::optional<UniformValue> light_value(const scene::Light& light, std::string_view semantic,
                                        const std::string& element, std::string& why_not) {
  using scene::LightKind;
  const bool spot = light.kind == LightKind::Spot;
  if (semantic == "light_color") return colour_value(light.color, element);
  if (semantic == "light_direction") {
    if (light.kind != LightKind::Point)
      return colour_value(scene::uploaded_light_direction(light), element);
    why_not = "the light is a point light";
  } else if (semantic == "light_position") {
    if (light.kind != LightKind::Directional) return colour_value(light.position, element);
    why_not = "the light is directional";
  } else if (semantic == "light_attenuation") {
    if (light.attenuation) return colour_value(*light.attenuation, element);
    why_not = "the light has no attenuation";
  } else if (semantic == "light_inner_cos" || semantic == "light_outer_cos") {
    // The host computes the cut-offs' cosines in double and uploads them as float.
    const double degrees =
        semantic == "light_inner_cos" ? light.inner_degrees : light.outer_degrees;
    if (spot) return UniformValue::of(static_cast<float>(scene::cosine_of_degrees(degrees)));
    why_not = "the light is not a spot light";
  }
  return std::nullopt;
}

// A light semantic's value: one light's ("light_color[1]"), every light's in an array uniform
// of as many elements, or the only light's.
std::optional<UniformValue> lights_value(const scene::Scene& s, std::string_view semantic,
                                         std::optional<std::size_t> index, const std::string& type,
                                         std::string& why_not) {
  const auto [element, size] = element_type(type);
  const std::size_t lights = s.lights.size();
  std::vector<std::size_t> which;
  if (index) {
    which = {*index};
  } else if (size > 0 && static_cast<std::size_t>(size) == lights) {
    for (std::size_t i = 0; i < lights; ++i) which.push_back(i);
  } else if (size == 0 && lights == 1) {
    which = {0};
  } else {
    why_not = size > 0 ? fmt::format("the scene has {} light{}, and the array has {} elements",
                                     lights, lights == 1 ? "" : "s", size)
                       : fmt::format(
                             "the scene has {} lights: bind it to one ('{}[0]') or "
                             "declare an array of {}",
                             lights, semantic, lights);
    return std::nullopt;
  }
  UniformValue out;
  for (const std::size_t i : which) {
    std::string why;
    const auto one = light_value(s.lights[i], semantic, element, why);
    if (!one) {
      why_not = fmt::format("light {}: {}", i, why);
      return std::nullopt;
    }
    out.type = one->type;
    out.values.insert(out.values.end(), one->values.begin(), one->values.end());
  }
  return out;
}

// The value a semantic stands for in this scene, or an explanation of why there is none.
std::optional<UniformValue> uniform_for(const scene::Scene& s, const std::string& bound,
                                        const std::string& type, std::string& why_not) {
  const auto [semantic, index] = scene::split_semantic(bound);
  if (scene::is_light_semantic(semantic)) return lights_value(s, semantic, index, type, why_not);
  const glm::dmat4 model = scene::model_matrix(s);
  if (semantic == "mvp_matrix")
    return matrix_value(scene::projection_matrix(s) * scene::view_matrix(s) * model, type);
  if (semantic == "model_matrix") return matrix_value(model, type);
  // In the form the scene's host computes it (the inverse transpose, or the cofactor form), with
  // the very function the reference evaluates, so both sides start from the same matrix.
  if (semantic == "normal_matrix")
    return matrix_value(reference::normal_matrix_in_form(model, s.model.normal_matrix_form), type);
  if (semantic == "ambient_light") {
    if (!s.ambient) {
      why_not = "the scene has no [ambient] table";
      return std::nullopt;
    }
    return colour_value(*s.ambient, type);
  }
  if (semantic == "eye_position") return colour_value(s.camera.eye, type);
  if (semantic == "sampler") {
    if (s.texture) return UniformValue::sampler(s.texture->unit);
    why_not = "the scene has no [texture] table";
    return std::nullopt;
  }
  if (semantic == "base_color") {
    if (s.base_color_source == scene::BaseColorSource::Attribute) {
      why_not = "the scene's base colour is a vertex attribute ([material] source)";
      return std::nullopt;
    }
    if (element_type(type).first == "vec4") return UniformValue::of(glm::vec4(s.base_color));
    return UniformValue::of(glm::vec3(glm::dvec3(s.base_color)));
  }
  const bool specular = s.model.specular != scene::Specular::None;
  if ((semantic == "shininess" || semantic == "specular_color") && !specular) {
    why_not = "the scene's lighting has no specular term ([lighting] specular)";
    return std::nullopt;
  }
  if (semantic == "shininess") return UniformValue::of(static_cast<float>(s.material.shininess));
  if (semantic == "specular_color") return colour_value(s.material.specular_color, type);
  if (semantic == "emissive_color") {
    if (!s.material.emissive) {
      why_not = "the scene's material has no emissive colour";
      return std::nullopt;
    }
    return colour_value(*s.material.emissive, type);
  }
  why_not = fmt::format("'{}' is not a uniform semantic", semantic);
  return std::nullopt;
}

// The scene's texture as the host uploads it to its unit.
runner::Texture draw_texture(const scene::Texture& texture) {
  runner::Texture out;
  out.unit = texture.unit;
  out.width = texture.image->width;
  out.height = texture.image->height;
  out.rgba = texture.image->rgba;
  out.filter = texture.filter;
  out.wrap_s = texture.wrap_s;
  out.wrap_t = texture.wrap_t;
  return out;
}

// A struct field's binding: its own name's, or its pattern's with the first index as "[]"
// ("u_Lights[].color" = "light_color" gives element i light i's colour).
std::optional<std::string> field_binding(const scene::Scene& s, const std::string& name) {
  if (const auto it = s.bindings.find(name); it != s.bindings.end()) return it->second;
  const auto open = name.find('[');
  const auto close = name.find(']', open);
  if (open == std::string::npos || close == std::string::npos) return std::nullopt;
  const std::string pattern = name.substr(0, open + 1) + name.substr(close);
  const auto it = s.bindings.find(pattern);
  if (it == s.bindings.end()) return std::nullopt;
  const auto [semantic, index] = scene::split_semantic(it->second);
  if (index || !scene::is_light_semantic(semantic)) return it->second;
  return fmt::format("{}{}", semantic, name.substr(open, close - open + 1));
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

// A struct uniform: each of its fields from the binding of its name or its pattern's.
bool bind_struct(const scene::Scene& s, const validator::InterfaceVariable& v,
                 runner::DrawRequest& r, std::set<std::string>& used_semantics,
                 Diagnostics& diags) {
  bool ok = true;
  for (const auto& [suffix, type] : v.fields) {
    const std::string name = v.name + suffix;
    const auto bound = field_binding(s, name);
    std::string why_not;
    std::optional<UniformValue> value;
    if (const auto written = s.uniform_values.find(name);
        !bound && written != s.uniform_values.end()) {
      used_semantics.insert("uniforms." + name);
      value = written_uniform(written->second, type, why_not);
    } else if (!bound) {
      why_not =
          "the scene binds nothing to it (add it, or its pattern with [], to [bindings], or set "
          "it in [uniforms])";
    } else {
      used_semantics.insert(*bound);
      value = uniform_for(s, *bound, type, why_not);
    }
    if (value) {
      r.uniforms[name] = *value;
      continue;
    }
    diags.error(s.path.string(), 0, 0, "bind-missing",
                fmt::format("the program uses uniform '{}'{} but {}", name,
                            bound ? fmt::format(" ({})", *bound) : "", why_not));
    ok = false;
  }
  return ok;
}

// The [bindings] semantics a varying takes: what the reference's vertex stage outputs.
bool is_vertex_output(const std::string& semantic) {
  return semantic == "world_normal" || semantic == "world_position" || semantic == "vertex_color";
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
  ProgramPlan plan{s, interface, {}, {"", "", ""}};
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
  if (s.texture && s.texture->image) r.textures = {draw_texture(*s.texture)};
  const std::string file = s.path.string();
  bool ok = true;
  std::set<std::string> used_semantics;
  for (const auto& [name, semantic] : s.bindings) {
    if (semantic == "world_normal") plan.outputs.normal = name;
    if (semantic == "world_position") plan.outputs.position = name;
    if (semantic == "vertex_color") plan.outputs.color = name;
  }
  for (const auto& pv : interface.variables) {
    const auto& v = pv.variable;
    const bool used = pv.used_in_vertex || pv.used_in_fragment;
    const auto bound = s.bindings.find(v.name);
    const bool output_semantic = bound != s.bindings.end() && is_vertex_output(bound->second);
    if (v.storage == Storage::Varying) {
      if (pv.in_vertex && pv.used_in_fragment) r.captured_varyings.push_back(v.name);
      if (bound != s.bindings.end() && !output_semantic) {
        diags.error(file, 0, 0, "bind-missing",
                    fmt::format("varying '{}' is bound to '{}', which is not a vertex output "
                                "(world_normal, world_position or vertex_color)",
                                v.name, bound->second));
        ok = false;
      }
      continue;
    }
    if (output_semantic && used) {
      diags.error(file, 0, 0, "bind-missing",
                  fmt::format("{} '{}' is bound to '{}', which only a varying can be",
                              to_string(v.storage), v.name, bound->second));
      ok = false;
      continue;
    }
    if (!used) continue;
    if (v.storage == Storage::Uniform && !v.fields.empty()) {
      ok = bind_struct(s, v, r, used_semantics, diags) && ok;
      continue;
    }
    const auto binding = s.bindings.find(v.name);
    const auto written = s.uniform_values.find(v.name);
    if (v.storage == Storage::Uniform && written != s.uniform_values.end()) {
      used_semantics.insert("uniforms." + v.name);
      std::string why_not;
      if (binding != s.bindings.end()) {
        diags.error(file, written->second.line, 0, "bind-conflict",
                    fmt::format("[uniforms] sets '{}', which the model owns: it is bound to '{}'",
                                v.name, binding->second));
        ok = false;
      } else if (auto value = written_uniform(written->second, v.type, why_not)) {
        r.uniforms[v.name] = *value;
      } else {
        diags.error(file, written->second.line, 0, "bind-missing",
                    fmt::format("the program uses uniform '{}' but {}", v.name, why_not));
        ok = false;
      }
      continue;
    }
    if (binding == s.bindings.end()) {
      diags.error(file, 0, 0, "bind-missing",
                  fmt::format("the program uses {} '{}' but the scene binds nothing to it (add it "
                              "to [bindings]{})",
                              to_string(v.storage), v.name,
                              v.storage == Storage::Uniform ? ", or set it in [uniforms]" : ""));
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
  if (s.ambient && !used_semantics.count("ambient_light")) {
    diags.warning(file, 0, 0, "bind-unused",
                  "the scene sets an ambient light but the program does not use it");
  }
  const bool colour_used =
      std::any_of(used_semantics.begin(), used_semantics.end(),
                  [](const std::string& semantic) { return semantic.starts_with("light_color"); });
  if (!colour_used && std::any_of(s.lights.begin(), s.lights.end(), [](const scene::Light& l) {
        return l.color != glm::dvec3(1.0);
      })) {
    diags.warning(file, 0, 0, "bind-unused",
                  "the scene sets a light colour but the program does not use it");
  }
  for (const auto& [name, literal] : s.uniform_values) {
    if (used_semantics.contains("uniforms." + name)) continue;
    diags.warning(
        file, literal.line, 0, "bind-unused",
        fmt::format("[uniforms] sets '{}', which is not an active uniform of the program", name));
  }
  if (!ok) return std::nullopt;
  return plan;
}

}  // namespace shadecheck::check
