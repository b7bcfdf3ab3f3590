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

// Reads standard input for "-": at most kMaxSourceBytes. Its stage is the one -S gives, else
// the one a marker comment before its first line of code names (// glsl: fragment), else the
// one --stdin-filename's extension says; nullopt with an input error when none says.
// Diagnostics name it `stdin_filename`, or <stdin> when that is empty.
std::optional<validator::SourceFile> read_standard_input(const std::string& stage_name,
                                                         const std::string& stdin_filename,
                                                         Diagnostics& diags);

// --stdin-filename NAME: the name standard input's diagnostics give it (an editor's buffer,
// a pre-commit hook's file).
void add_stdin_filename_option(CLI::App* command, std::string& name);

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
  std::vector<std::string> names;  // of a host file's shaders: the variable, property or id
};

// Which of a host file's shaders (by index into `shaders`) make programs, and a note at each
// that none takes (sources::pair_shaders).
struct HostPrograms {
  std::vector<std::pair<std::size_t, std::size_t>> programs;  // vertex, fragment
  Diagnostics notes;
};
HostPrograms host_programs(const std::vector<validator::SourceFile>& shaders,
                           const std::vector<std::string>& names);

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
