// The GLSL that a JavaScript, TypeScript or HTML file carries: string literals, concatenations
// of them, template literals without substitutions and <script type="x-shader/..."> elements,
// each with the way back from its text to the line and column of the file it was found in.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::sources {

enum class HostKind { JavaScript, TypeScript, Tsx, Html };

// From the extension: .js .mjs .cjs .jsx, .ts .mts .cts, .tsx, .html .htm; nullopt otherwise.
std::optional<HostKind> host_kind_from_path(const std::filesystem::path& path);

enum class ShaderStage { Vertex, Fragment };

struct HostPosition {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in bytes
};

// Where the bytes of a shader's text came from. Each run is a stretch of the text whose bytes
// stand one after another on one line of the host file; an escape such as \n is one byte of
// text over the two of the host.
struct HostRun {
  std::size_t offset = 0;  // into the shader's text
  HostPosition at;         // of the run's first byte in the host file
};

class TextMap {
 public:
  // Appends `length` bytes of text that stand at `at` onwards in the host, on one line.
  void append(std::size_t offset, HostPosition at);
  // The host position of the text's byte at `offset` (the last byte's for one past the end).
  HostPosition at(std::size_t offset) const;
  const std::vector<HostRun>& runs() const { return runs_; }

 private:
  std::vector<HostRun> runs_;
};

struct EmbeddedShader {
  std::string text;
  TextMap map;
  std::optional<ShaderStage> stage;
  std::string stage_reason;  // "script type x-shader/x-vertex", "name VSHADER_SOURCE", ...
  std::string name;          // the variable, property or element id it was found under
  HostPosition start;        // of the literal (or element) in the host file
};

// A literal that looks like GLSL but whose value is only known when the code runs.
struct SkippedLiteral {
  HostPosition at;
  std::string reason;
};

// Something the file's parser could not make sense of: shaders in that part may be missed, or,
// where the parser gave up on the whole script (`gave_up`), every shader in it.
struct ParseProblem {
  HostPosition at;
  std::string message;
  bool gave_up = false;
};

struct Extraction {
  std::vector<EmbeddedShader> shaders;  // in the order they stand in the file
  std::vector<SkippedLiteral> skipped;
  std::vector<ParseProblem> problems;
};

// Finds the shaders in a file's bytes. Never throws for any input; a file that does not parse
// still yields the shaders of the parts that do.
Extraction extract_shaders(std::string_view bytes, HostKind kind);

}  // namespace shadecheck::sources
