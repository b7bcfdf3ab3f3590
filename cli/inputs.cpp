#include "cli/inputs.h"

#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "cli/input_list.h"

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
    if (auto source = validator::load_source(path, stage, diags)) {
      inputs.sources.push_back(std::move(*source));
    } else {
      inputs.input_error = true;
    }
  }
  return inputs;
}

std::optional<validator::SourceFile> read_standard_input(const std::string& stage_name,
                                                         Diagnostics& diags) {
  const std::string name(kStandardInputName);
  const auto stage = validator::stage_from_name(stage_name);
  if (!stage) {
    diags.error(name, 0, 0, "input",
                "standard input has no file name to tell the stage by: give -S vert or -S frag");
    return std::nullopt;
  }
  std::string text;
  char chunk[1 << 16];
  while (std::cin.read(chunk, sizeof chunk) || std::cin.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(std::cin.gcount()));
    // One byte past the limit is enough to refuse it; the rest is never read.
    if (text.size() > validator::kMaxSourceBytes) break;
  }
  return validator::SourceFile{name, std::move(text), *stage};
}

std::vector<std::vector<std::string>> pair_paths(const std::vector<std::string>& paths,
                                                 std::optional<validator::Stage> forced) {
  using validator::Stage;
  auto stage_of = [&](const std::string& path) {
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

}  // namespace shadecheck::cli
