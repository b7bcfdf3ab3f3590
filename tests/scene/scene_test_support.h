// Writes small scene files into a fresh temporary folder, reads them back, and keeps the
// diagnostics, so each test states a scene and the exact errors it must produce.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <unistd.h>

#include <gtest/gtest.h>

#include "report/diagnostic.h"
#include "scene/scene_reader.h"

namespace shadecheck::scene::testing {

// A valid scene; tests change one line of it. Line numbers are fixed:
//  1 [program]  4 [geometry]  6 [material]  8 [light]  12 [view]  16 [projection]
// 20 [canvas]  23 [lighting]
inline constexpr std::string_view kValidScene = R"([program]
vertex = "a.vert"
fragment = "a.frag"
[geometry]
shape = "cube"
[material]
color = [1.0, 0.0, 0.0, 1.0]
[light]
kind = "directional"
color = [1.0, 1.0, 1.0]
direction = [0.5, 3.0, 4.0]
[view]
eye = [3.0, 3.0, 7.0]
center = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
[projection]
fovy = 30.0
near = 1.0
far = 100.0
[canvas]
width = 400
height = 400
[lighting]
evaluation = "per-vertex"
normal_matrix = false
)";

// kValidScene with the first occurrence of from replaced by to (from must occur).
inline std::string edited(std::string_view from, std::string_view to,
                          std::string text = std::string(kValidScene)) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the scene: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class SceneDir {
 public:
  SceneDir() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("shadecheck-scene-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
    write("a.vert", "void main() { gl_Position = vec4(0.0); }\n");
    write("a.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
  }
  ~SceneDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  SceneDir(const SceneDir&) = delete;
  SceneDir& operator=(const SceneDir&) = delete;

  std::filesystem::path write(const std::string& name, std::string_view text) const {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  const std::filesystem::path& path() const { return dir_; }

  // Reads text as test.scene.toml; the diagnostics stay in diags.
  std::optional<Scene> read(std::string_view text) {
    diags = Diagnostics{};
    return read_scene(write("test.scene.toml", text), diags);
  }

  Diagnostics diags;

 private:
  std::filesystem::path dir_;
};

// "line:column rule message", the form the error tests compare against.
inline std::string show(const Diagnostic& d) {
  return std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.rule + " " + d.message;
}

inline std::vector<std::string> shown(const Diagnostics& diags) {
  std::vector<std::string> lines;
  for (const auto& d : diags.items()) lines.push_back(show(d));
  return lines;
}

}  // namespace shadecheck::scene::testing
