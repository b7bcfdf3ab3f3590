#include "cli/inputs.h"

#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "cli/input_list.h"
#include "report/file_kind.h"
#include "sources/host_file.h"
#include "sources/programs.h"
#include "sources/stage.h"

namespace shadecheck::cli {

LoadedInputs load_inputs(const std::vector<std::string>& paths, const std::string& stage_name,
                         Diagnostics& diags) {
  LoadedInputs inputs;
  if (paths.size() > kMaxFiles) {
    diags.error("", 0, 0, "input",
                fmt::format("{} files given; the limit is {}", paths.size(), kMaxFiles));
    inputs.input_error = true;
    return inputs;
  }
  std::optional<validator::Stage> stage;
  if (!stage_name.empty()) stage = validator::stage_from_name(stage_name);
  for (const auto& path : paths) {
    if (auto file = load_shaders(path, stage, diags)) {
      for (auto& source : file->shaders) inputs.sources.push_back(std::move(source));
    } else {
      inputs.input_error = true;
    }
  }
  return inputs;
}

namespace {

// The stage a marker comment before the shader's first line of code names: `// glsl: fragment`
// or `/* glsl: vertex */`, as in a JavaScript file.
std::optional<validator::Stage> stage_from_leading_comments(std::string_view text) {
  std::size_t at = 0;
  while (true) {
    at = text.find_first_not_of(" \t\r\n", at);
    if (at == std::string_view::npos) return std::nullopt;
    std::size_t end;
    if (text.substr(at, 2) == "//") {
      end = text.find('\n', at);
      if (end == std::string_view::npos) end = text.size();
    } else if (text.substr(at, 2) == "/*") {
      end = text.find("*/", at + 2);
      if (end == std::string_view::npos) return std::nullopt;
      end += 2;
    } else {
      return std::nullopt;
    }
    if (auto marker = sources::parse_marker(text.substr(at, end - at)); marker && marker->stage)
      return *marker->stage == sources::ShaderStage::Vertex ? validator::Stage::Vertex
                                                            : validator::Stage::Fragment;
    at = end;
  }
}

}  // namespace

std::optional<validator::SourceFile> read_standard_input(const std::string& stage_name,
                                                         const std::string& stdin_filename,
                                                         Diagnostics& diags) {
  const std::string name =
      stdin_filename.empty() ? std::string(kStandardInputName) : stdin_filename;
  std::string text;
  char chunk[1 << 16];
  while (std::cin.read(chunk, sizeof chunk) || std::cin.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(std::cin.gcount()));
    // One byte past the limit is enough to refuse it; the rest is never read.
    if (text.size() > validator::kMaxSourceBytes) break;
  }
  auto stage = validator::stage_from_name(stage_name);
  if (!stage) stage = stage_from_leading_comments(text);
  if (!stage && !stdin_filename.empty()) stage = validator::stage_from_path(stdin_filename);
  if (!stage) {
    diags.error(name, 0, 0, "input",
                "standard input does not say its stage: give -S vert or -S frag, start it with "
                "a marker comment (// glsl: fragment), or name it with --stdin-filename A.frag");
    return std::nullopt;
  }
  return validator::SourceFile{name, std::move(text), *stage};
}

std::vector<std::vector<std::string>> pair_paths(const std::vector<std::string>& paths,
                                                 std::optional<validator::Stage> forced) {
  using validator::Stage;
  // A JavaScript, TypeScript or HTML file makes its programs of its own shaders.
  auto stage_of = [&](const std::string& path) -> std::optional<Stage> {
    if (is_host_file(path)) return std::nullopt;
    return forced ? forced : validator::stage_from_path(path);
  };
  if (paths.size() == 2 && stage_of(paths[0]) && stage_of(paths[1]) &&
      stage_of(paths[0]) != stage_of(paths[1])) {
    return stage_of(paths[0]) == Stage::Vertex
               ? std::vector<std::vector<std::string>>{{paths[0], paths[1]}}
               : std::vector<std::vector<std::string>>{{paths[1], paths[0]}};
  }
  std::vector<std::vector<std::string>> groups;
  std::map<std::string, std::size_t> group_of_stem;
  for (const auto& path : paths) {
    const auto stage = stage_of(path);
    const auto stem = std::filesystem::path(path).replace_extension().string();
    auto it = stage ? group_of_stem.find(stem) : group_of_stem.end();
    if (it != group_of_stem.end() && groups[it->second].size() == 1 &&
        stage_of(groups[it->second][0]) != stage) {
      auto& group = groups[it->second];
      if (stage == Stage::Vertex)
        group.insert(group.begin(), path);
      else
        group.push_back(path);
      continue;
    }
    if (stage) group_of_stem[stem] = groups.size();
    groups.push_back({path});
  }
  return groups;
}

void report_unpaired(const std::string& path, std::optional<validator::Stage> forced,
                     Diagnostics& diags) {
  const auto stage = forced ? forced : validator::stage_from_path(path);
  const bool vertex = stage == validator::Stage::Vertex;
  const auto stem = std::filesystem::path(path).replace_extension().string();
  diags.error(path, 0, 0, "input",
              fmt::format("no {} shader named {}.{} to make a program with",
                          vertex ? "fragment" : "vertex", stem, vertex ? "frag" : "vert"));
}

bool is_host_file(const std::string& path) {
  return sources::host_kind_from_path(path).has_value();
}

namespace {

// Reads a JavaScript, TypeScript or HTML file whole: a regular file within kMaxHostBytes.
std::optional<std::string> read_host_file(const std::string& path, Diagnostics& diags) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    diags.error(path, 0, 0, "input", "no such file");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    diags.error(path, 0, 0, "input", not_regular_file_reason(status));
    return std::nullopt;
  }
  auto bytes = validator::read_regular_file(path, kMaxHostBytes, diags);
  if (!bytes) return std::nullopt;
  if (bytes->size() > kMaxHostBytes) {
    diags.error(path, 0, 0, "input",
                fmt::format("file is over the limit of {} bytes for a JavaScript, TypeScript or "
                            "HTML file",
                            kMaxHostBytes));
    return std::nullopt;
  }
  return bytes;
}

std::shared_ptr<const validator::SourceOrigin> origin_of(const std::string& path,
                                                         const sources::EmbeddedShader& shader) {
  auto origin = std::make_shared<validator::SourceOrigin>();
  origin->files.push_back(path);
  origin->start = {0, shader.start.line, shader.start.column};
  for (const auto& run : shader.map.runs())
    origin->runs.push_back({run.offset, 0, run.at.line, run.at.column});
  return origin;
}

}  // namespace

std::optional<FileShaders> load_shaders(const std::string& path,
                                        std::optional<validator::Stage> stage, Diagnostics& diags) {
  const auto kind = sources::host_kind_from_path(path);
  if (!kind) {
    auto source = validator::load_source(path, stage, diags);
    if (!source) return std::nullopt;
    FileShaders file;
    file.shaders.push_back(std::move(*source));
    return file;
  }
  const auto bytes = read_host_file(path, diags);
  if (!bytes) return std::nullopt;
  const sources::Extraction found = sources::extract_shaders(*bytes, *kind);
  FileShaders file;
  file.host = true;
  bool usable = true;
  bool gave_up = false;
  for (const auto& problem : found.problems) {
    // A script the parser gave up on is an input that was not checked, not a remark.
    gave_up = gave_up || problem.gave_up;
    diags.add({problem.gave_up ? Severity::Error : Severity::Note, path, problem.at.line,
               problem.at.column, problem.gave_up ? "input" : "", problem.message});
  }
  for (const auto& skipped : found.skipped) {
    diags.add({Severity::Note, path, skipped.at.line, skipped.at.column, "",
               "shader not checked: " + skipped.reason});
  }
  for (const auto& shader : found.shaders) {
    std::optional<validator::Stage> shader_stage = stage;
    if (shader.stage) {
      shader_stage = *shader.stage == sources::ShaderStage::Vertex ? validator::Stage::Vertex
                                                                   : validator::Stage::Fragment;
    }
    if (!shader_stage) {
      diags.error(path, shader.start.line, shader.start.column, "input",
                  "cannot tell this shader's stage: name it (VSHADER_SOURCE, vertexShader, vs / "
                  "FSHADER_SOURCE, fragmentShader, fs), mark it /* glsl: vertex */, or give -S "
                  "vert|frag");
      usable = false;
      continue;
    }
    // Named for where it starts, so that the shaders of one file stay apart until their
    // diagnostics are mapped back, and a message that names the shader says which one.
    const std::string name = fmt::format("{}:{}:{}", path, shader.start.line, shader.start.column);
    validator::SourceFile source(name, shader.text, *shader_stage, origin_of(path, shader));
    Diagnostics problems;
    if (!validator::check_source_text(name, source.text, problems)) {
      validator::map_to_origin(source, problems);
      diags.append(problems);
      usable = false;
      continue;
    }
    file.shaders.push_back(std::move(source));
    file.names.push_back(shader.name);
  }
  if (gave_up) return std::nullopt;
  if (found.shaders.empty()) {
    diags.add({Severity::Note, path, 0, 0, "",
               "no GLSL shader found in this file (a string or template literal with "
               "'void main(', a glsl`...` template, a /* glsl */ comment, or a <script "
               "type=\"x-shader/x-vertex\"> element)"});
  }
  if (!usable) return std::nullopt;
  return file;
}

HostPrograms host_programs(const std::vector<validator::SourceFile>& shaders,
                           const std::vector<std::string>& names) {
  std::vector<sources::NamedShader> named;
  for (std::size_t i = 0; i < shaders.size(); ++i) {
    named.push_back({shaders[i].stage == validator::Stage::Vertex ? sources::ShaderStage::Vertex
                                                                  : sources::ShaderStage::Fragment,
                     i < names.size() ? names[i] : std::string()});
  }
  const auto pairing = sources::pair_shaders(named);
  HostPrograms found;
  for (const auto& program : pairing.programs)
    found.programs.emplace_back(program.vertex, program.fragment);
  for (const auto& unpaired : pairing.unpaired) {
    const auto& source = shaders[unpaired.shader];
    Diagnostics note;
    note.add({Severity::Note, source.path, 0, 0, "", "not linked: " + unpaired.reason});
    validator::map_to_origin(source, note);
    found.notes.append(note);
  }
  return found;
}

void add_preprocess_options(CLI::App* command, PreprocessArgs& args) {
  command
      ->add_option("-D,--define-macro", args.defines,
                   "Define a macro before the shader: NAME or NAME=VALUE (repeatable)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            return validator::parse_define(value) ? std::string()
                                                  : "-D takes NAME or NAME=VALUE, NAME an "
                                                    "identifier: " +
                                                        value;
          },
          "NAME[=VALUE]"))
      ->allow_extra_args(false);
  command
      ->add_option("-U,--undef-macro", args.undefines,
                   "Undefine a macro after every -D (repeatable)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            return validator::parse_define(value) && value.find('=') == std::string::npos
                       ? std::string()
                       : "-U takes NAME, an identifier: " + value;
          },
          "NAME"))
      ->allow_extra_args(false);
  command
      ->add_option("-I,--include-dir", args.include_dirs,
                   "A folder #include searches after the including file's own (repeatable)")
      ->allow_extra_args(false);
}

validator::PreprocessOptions preprocess_options(const PreprocessArgs& args) {
  validator::PreprocessOptions options;
  for (const auto& define : args.defines) {
    if (auto macro = validator::parse_define(define)) options.macros.push_back(*macro);
  }
  for (const auto& name : args.undefines) options.macros.push_back({false, name, ""});
  options.include_dirs = args.include_dirs;
  return options;
}

}  // namespace shadecheck::cli

namespace shadecheck::cli {

void add_stdin_filename_option(CLI::App* command, std::string& name) {
  command->add_option("--stdin-filename", name,
                      "The name diagnostics give standard input (-), and whose extension tells "
                      "its stage when -S does not");
}

}  // namespace shadecheck::cli
