// The extremes catalogue (shaders/extremes/catalogue.toml): which scenes push which number to an
// extreme, the rule of the specification each reaches, and the robust change suggested for it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostic.h"

namespace shadecheck::extremes {

// A change the host makes in double before upload, on top of the scene.
enum class HostChange {
  None,
  CameraRelative,        // positions relative to the eye: the model matrix, the light, the eye at 0
  CofactorNormalMatrix,  // u_NormalMatrix in the cofactor form instead of the inverse transpose
  UnitNormals,    // every normal normalised in double before upload ([mesh] normalize_normals)
  CullBackFaces,  // gl.enable(gl.CULL_FACE), gl.cullFace(gl.BACK) ([rasterization] cull_face)
};

// "none", "camera-relative", "cofactor-normal-matrix", "unit-normals", "cull-back-faces"
std::string_view to_string(HostChange change);

struct RobustVariant {
  std::string change;           // what to change, as advice a person can act on
  std::filesystem::path scene;  // the variant's scene; the case's own when empty
  HostChange host = HostChange::None;
};

struct Case {
  std::string name;
  std::string covers;           // the extreme input it exercises, in words the report shows
  std::filesystem::path scene;  // absolute, or relative to the working directory
  std::string rule;             // the spec's rule that leaves its result undefined; may be empty
  std::optional<RobustVariant> robust;
};

struct Catalogue {
  std::filesystem::path file;
  std::vector<Case> cases;
};

// Reads `path`: a catalogue.toml, or a folder holding one. Every problem is an error with rule
// "extremes-catalogue"; a case with an error is left out and the others are kept, so one bad
// entry costs one case. nullopt when the file itself cannot be read or parsed. Never throws.
std::optional<Catalogue> read_catalogue(const std::filesystem::path& path, Diagnostics& diags);

}  // namespace shadecheck::extremes
