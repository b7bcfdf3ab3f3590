// A scene: what the chapter's JavaScript sets up around one program, and the lighting model
// the program is meant to implement. The runner binds it; the reference evaluates it.
// The reference reads only this, never the shader's text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "scene/mesh_file.h"

namespace shadecheck::scene {

// The chapter's cube, the samples' sphere, or a mesh from a file ([geometry] shape = "mesh").
enum class Shape { Cube, Sphere, Mesh };
enum class LightKind { Directional, Point, Spot };
// The specular term the program adds (docs/scene-format.md [lighting] specular): none (the
// chapter's), Phong's reflect(-L, N) against the view direction, or Blinn-Phong's half vector.
enum class Specular { None, Phong, BlinnPhong };
enum class Evaluation { PerVertex, PerFragment };

// Where the base colour comes from: a per-vertex attribute (a_Color), a constant the shader
// itself writes (the sphere samples set white inside the vertex shader), a uniform the host
// sets to [material] color, or a 2D texture read at the mesh's texture coordinates ([texture]).
enum class BaseColorSource { Attribute, Shader, Uniform, Texture };

// How a texture is sampled (texParameteri): GL_NEAREST or GL_LINEAR for both minification and
// magnification (there are no mipmaps), and GL_CLAMP_TO_EDGE, GL_REPEAT or GL_MIRRORED_REPEAT
// on each axis.
enum class TextureFilter { Nearest, Linear };
enum class TextureWrap { ClampToEdge, Repeat, MirroredRepeat };

// RGBA, 8 bits a channel, rows bottom to top: row 0 holds t = 0, as GL stores an upload.
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

// [texture]: the base colour's texture, as the host makes and uploads it.
struct Texture {
  enum class Source { Checkerboard, Gradient, File };
  Source source = Source::Checkerboard;
  std::filesystem::path file;  // Source::File: a PNG, resolved against the scene's folder
  TextureFilter filter = TextureFilter::Nearest;
  TextureWrap wrap_s = TextureWrap::Repeat;
  TextureWrap wrap_t = TextureWrap::Repeat;
  int unit = 0;                   // the texture unit the sampler uniform names
  double coordinate_scale = 1.0;  // the host multiplies each texture coordinate before upload
  std::shared_ptr<const TextureImage> image;  // shared: a scene is copied per program and backend
};

// The largest texture side the reader makes or reads (and the runner draws).
inline constexpr int kMaxTextureSide = 4096;

// How the host computes u_NormalMatrix: the chapter's inverse transpose of the model matrix, or
// the cofactor form (det(M) times the inverse transpose, computed without the division and
// scaled to a largest entry of 1), which stays finite and usable where M is singular or nearly
// so. [lighting] normal_matrix_form = "cofactor" asks for it; the extremes study's host-side
// variant sets it in code.
enum class NormalMatrixForm { InverseTranspose, Cofactor };

// Which faces GL culls before rasterisation (glEnable(GL_CULL_FACE) and glCullFace), with GL's
// default front face: counter-clockwise in window coordinates. The chapter never culls; a host
// that draws a closed mesh may, and a flattened one needs it to stay defined ([rasterization]).
enum class CullFace { None, Back, Front };

struct Geometry {
  Shape shape = Shape::Cube;
  double half_size = 1.0;  // cube: half the edge length (Listing 8.1 uses 1)
  int divisions = 13;      // sphere: SPHERE_DIV of the book's samples
  // mesh: the file (resolved against the scene's folder), where its normals come from, and what
  // the reader made of it; shared, since a scene is copied per program and per backend.
  std::filesystem::path file;
  MeshNormals normals = MeshNormals::File;
  std::shared_ptr<const Mesh> file_mesh;
};

struct Light {
  LightKind kind = LightKind::Directional;
  glm::dvec3 color{1.0};
  // Directional: towards the light; spot: the cone's axis, from the light. World space.
  glm::dvec3 direction{0.0, 0.0, 1.0};
  bool normalize_direction = true;  // the host normalises it before upload (Listing 8.1)
  glm::dvec3 position{0.0};         // point and spot: world space
  // Point and spot light: 1 / (c + l d + q d^2) of the distance d, with (c, l, q) this.
  std::optional<glm::dvec3> attenuation;
  // Spot light: full light within inner_degrees of the axis, none past outer_degrees, and in
  // between smoothstep(cos(outer), cos(inner), cos) of the angle's cosine, or, with a hard
  // edge, full light within outer_degrees.
  double inner_degrees = 0.0;
  double outer_degrees = 30.0;
  bool smooth_edge = true;
};

// The most lights a scene may declare ([[lights]]).
inline constexpr std::size_t kMaxLights = 8;

// The lighting model the program is meant to implement (Equations 8.1 to 8.4).
struct LightingModel {
  Evaluation evaluation = Evaluation::PerVertex;
  bool uses_normal_matrix = false;  // normals go through the inverse transpose of the model matrix
  // Knobs for models other than the chapter's, which the verifier evaluates to say what a
  // failing program computes instead ("the image matches the model without the clamp").
  bool clamp_cosine = true;                   // max(dot(L, N), 0) of Listing 8.1 line 16
  bool normalize_interpolated_normal = true;  // normalize(v_Normal) of Listing 8.5 line 34
  // The extremes study's robust formulations ([lighting] normalize = "robust" in a scene file;
  // docs/extremes.md): every normalize is the guarded, pre-scaled one, which returns vec3(0) for
  // a zero vector instead of NaN and neither overflows nor underflows in dot().
  bool robust_normalize = false;
  NormalMatrixForm normal_matrix_form = NormalMatrixForm::InverseTranspose;
  Specular specular = Specular::None;
  // The specular term only where the diffuse one is lit (dot(N, L) > 0): a surface facing away
  // from a light shows no highlight of it. [lighting] specular_gated = false drops the test.
  bool specular_gated = true;
  // A model no scene file declares: each point or spot light's attenuation applied twice, which
  // the diagnosis tries on a failing program.
  bool attenuation_twice = false;
};

// [material]'s terms beyond the base colour, each used only where the lighting model says.
struct Material {
  glm::dvec3 specular_color{1.0};
  double shininess = 32.0;             // the exponent of the specular term
  std::optional<glm::dvec3> emissive;  // added to the lit colour when present
};

// [mesh]: changes to the harness mesh the extremes catalogue needs (the chapter never makes them).
struct MeshOptions {
  double normal_scale = 1.0;  // every normal multiplied by it (in double, then stored as float)
  // The host normalises every normal in double after the scale, before upload: what a robust
  // host does, so that the shader never sees a denormal or a huge normal. A zero one stays zero.
  bool normalize_normals = false;
};

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 center{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fovy_degrees = 30.0;
  double near = 1.0;
  double far = 100.0;
};

// One step of the model matrix, applied in order like cuon-matrix's Matrix4 methods
// (setTranslate then rotate means M = T * R).
struct Transform {
  enum class Kind { Translate, Rotate, Scale } kind = Kind::Translate;
  glm::dvec3 vector{0.0};  // translation, scale factors, or rotation axis
  double angle_degrees = 0.0;
};

struct Animation {
  glm::dvec3 axis{0.0, 1.0, 0.0};
  double degrees_per_second = 30.0;
  double angle_degrees = 0.0;  // the fixed angle this scene checks
};

// A value [uniforms] gives a uniform the lighting model does not own (a mode switch, a gamma, a
// weight), as the file writes it: the numbers in order, nested arrays flattened (a mat2 as
// [[a, b], [c, d]], its columns), booleans as 0 and 1. The check uploads it as written, in the
// type the program declares.
struct UniformLiteral {
  std::vector<double> values;
  bool booleans = false;  // every value was written as true or false
  bool integers = true;   // every value was written as a TOML integer
  int line = 0;           // where the file writes it, for a plan-time message
};

struct Scene {
  std::string name;            // e.g. "LightedCube"
  std::filesystem::path path;  // the scene file
  std::filesystem::path vertex_shader;
  std::filesystem::path fragment_shader;

  Geometry geometry;
  glm::dvec4 base_color{1.0, 0.0, 0.0, 1.0};
  BaseColorSource base_color_source = BaseColorSource::Attribute;
  std::vector<Light> lights{Light{}};  // 1 to kMaxLights, in the order the file lists them
  std::optional<glm::dvec3> ambient;   // Equation 8.2 when present ([ambient])
  Material material;
  std::optional<Texture> texture;  // present exactly where base_color_source is Texture
  LightingModel model;
  std::vector<Transform> model_transforms;
  std::optional<Animation> animation;  // applied after model_transforms
  Camera camera;
  int width = 400;
  int height = 400;
  glm::dvec4 clear_color{0.0, 0.0, 0.0, 1.0};
  // [canvas] nothing_drawn = true: the scene means the program to draw nothing on screen, so a
  // run that compares no pixel passes instead of being `empty`.
  bool nothing_drawn = false;
  CullFace cull_face = CullFace::None;

  // Shader interface name -> semantic ("position", "normal", "color", "mvp_matrix",
  // "model_matrix", "normal_matrix", "light_color", "light_direction", "light_position",
  // "ambient_light", ...; binding_semantics() lists them, and a light's semantic may name one
  // light, "light_color[1]"). Filled with the chapter's names unless the scene overrides them.
  std::map<std::string, std::string> bindings;

  // Field path -> where its value comes from ("chapter: Listing 8.1", "samples", "chosen: ...").
  std::map<std::string, std::string> provenance;

  // Optional extras for extreme cases (docs/scene-format.md, [mesh], [uniforms], model.singular).
  MeshOptions mesh;
  bool allow_singular_model = false;  // [model] singular = true: zero scale factors allowed
  std::vector<std::string> uniform_overrides;  // the [uniforms] keys the file sets, in file order
  // [uniforms] entries for uniforms the model does not own, by the uniform's name.
  std::map<std::string, UniformLiteral> uniform_values;
};

// Matrices the host computes, in double, from the scene.
glm::dmat4 model_matrix(const Scene& scene);
glm::dmat4 view_matrix(const Scene& scene);
glm::dmat4 projection_matrix(const Scene& scene);
// cos(degrees) in double, as the host computes a spot light's cut-off before upload.
double cosine_of_degrees(double degrees);
// A light's direction as the host uploads it (normalised when the scene says the host does).
glm::dvec3 uploaded_light_direction(const Light& light);

}  // namespace shadecheck::scene
