// Reading the shader files a command names, and pairing them into programs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "report/diagnostic.h"
#include "validator/source.h"

namespace shadecheck::cli {

struct LoadedInputs {
  std::vector<validator::SourceFile> sources;
  bool input_error = false;  // some file could not be used: the command exits 2
};

// The commands that hold every file's text at once (reflect, port) refuse more than kMaxFiles
// files (docs/limits.md); lint and validate stream and have no such limit.
inline constexpr std::size_t kMaxFiles = 4096;

// Each path's shaders (load_shaders): a JavaScript, TypeScript or HTML file gives all of its.
LoadedInputs load_inputs(const std::vector<std::string>& paths, const std::string& stage_name,
                         Diagnostics& diags);

// Reads standard input for "-": at most kMaxSourceBytes, with the stage -S gives (it is
// required there). nullopt with an input error otherwise.
std::optional<validator::SourceFile> read_standard_input(const std::string& stage_name,
                                                         Diagnostics& diags);

// The paths grouped into programs (two files of two stages are one; otherwise A.vert goes with
// A.frag by stem), the stage taken from `forced` or the extension. Every path is in
// exactly one group, in the order of its first member; a path with no partner is a group of one.
std::vector<std::vector<std::string>> pair_paths(const std::vector<std::string>& paths,
                                                 std::optional<validator::Stage> forced);

// The input error of a path pair_paths left alone: "no fragment shader named A.frag to make a
// program with".
void report_unpaired(const std::string& path, std::optional<validator::Stage> forced,
                     Diagnostics& diags);

// JavaScript, TypeScript and HTML files (by extension) are read for the shaders in them
// (docs/sources.md); every other file is a shader.
bool is_host_file(const std::string& path);

// The largest JavaScript, TypeScript or HTML file read (docs/limits.md): a bundle is larger than
// any one shader.
inline constexpr std::size_t kMaxHostBytes = std::size_t{16} << 20;

struct FileShaders {
  std::vector<validator::SourceFile> shaders;  // in the order they stand in the file
  bool host = false;  // found in a JavaScript, TypeScript or HTML file: each has an origin
};

// A file's shaders: the shader file itself, or the shaders a JavaScript, TypeScript or HTML
// file holds, with notes for the literals skipped and for a file that holds none. `stage` (-S)
// is the stage of a shader file, and of an embedded shader whose stage its file does not say.
// nullopt with an input error when the file (or a shader in it) cannot be used.
std::optional<FileShaders> load_shaders(const std::string& path,
                                        std::optional<validator::Stage> stage, Diagnostics& diags);

// -D NAME[=VALUE], -U NAME and -I DIR, as glslangValidator takes them.
struct PreprocessArgs {
  std::vector<std::string> defines;
  std::vector<std::string> undefines;
  std::vector<std::string> include_dirs;
};
void add_preprocess_options(CLI::App* command, PreprocessArgs& args);
validator::PreprocessOptions preprocess_options(const PreprocessArgs& args);

}  // namespace shadecheck::cli
