#include "sources/programs.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace shadecheck::sources {

namespace {

// A name's words: split at every character that is not a letter or digit, and where a lower
// case letter is followed by an upper case one (vsSource, pickingVertex).
std::vector<std::string> words_of(std::string_view name) {
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      if (!words.back().empty()) words.emplace_back();
      continue;
    }
    if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])) &&
        !words.back().empty())
      words.emplace_back();
    words.back() += static_cast<char>(std::tolower(c));
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

bool stage_word(const std::string& word) {
  static const char* const kWords[] = {"vertex", "vert", "vs",  "vsh", "vshader", "fragment",
                                       "frag",   "fs",   "fsh", "ps",  "fshader", "pixel"};
  return std::find(std::begin(kWords), std::end(kWords), word) != std::end(kWords);
}

std::string_view stage_name(ShaderStage stage) {
  return stage == ShaderStage::Vertex ? "vertex" : "fragment";
}

}  // namespace

std::string name_without_stage(std::string_view name) {
  std::string stem;
  for (auto word : words_of(name)) {
    if (stage_word(word)) continue;
    // A stage spelled into a longer word: vertexshader, fragshader.
    for (const char* part : {"vertex", "fragment", "vshader", "fshader"}) {
      if (const auto at = word.find(part); at != std::string::npos)
        word.erase(at, std::string_view(part).size());
    }
    if (word.empty()) continue;
    if (!stem.empty()) stem += '_';
    stem += word;
  }
  return stem;
}

ShaderPairing pair_shaders(const std::vector<NamedShader>& shaders) {
  ShaderPairing pairing;
  std::vector<std::size_t> vertices, fragments;
  for (std::size_t i = 0; i < shaders.size(); ++i)
    (shaders[i].stage == ShaderStage::Vertex ? vertices : fragments).push_back(i);
  if (vertices.size() == 1 && fragments.size() == 1) {
    pairing.programs.push_back({vertices[0], fragments[0]});
    return pairing;
  }
  // Shaders named alike but for the stage, one of each stage to a name.
  std::map<std::string, std::vector<std::size_t>> by_stem[2];
  for (std::size_t i = 0; i < shaders.size(); ++i) {
    if (shaders[i].name.empty()) continue;
    by_stem[shaders[i].stage == ShaderStage::Vertex ? 0 : 1][name_without_stage(shaders[i].name)]
        .push_back(i);
  }
  // A name may come round again (a bundle of modules that each say VSHADER_SOURCE and
  // FSHADER_SOURCE): its shaders pair in turn when the stages alternate, one of each.
  std::vector<bool> paired(shaders.size(), false);
  for (const auto& [stem, same_vertex] : by_stem[0]) {
    const auto found = by_stem[1].find(stem);
    if (found == by_stem[1].end() || found->second.size() != same_vertex.size()) continue;
    const auto& same_fragment = found->second;
    // Each pair's two shaders stand after the pair before it.
    bool alternate = true;
    for (std::size_t k = 1; k < same_vertex.size(); ++k) {
      if (std::min(same_vertex[k], same_fragment[k]) <
          std::max(same_vertex[k - 1], same_fragment[k - 1]))
        alternate = false;
    }
    if (!alternate) continue;
    for (std::size_t k = 0; k < same_vertex.size(); ++k) {
      pairing.programs.push_back({same_vertex[k], same_fragment[k]});
      paired[same_vertex[k]] = paired[same_fragment[k]] = true;
    }
  }
  std::sort(pairing.programs.begin(), pairing.programs.end(),
            [](const auto& a, const auto& b) { return a.vertex < b.vertex; });
  for (std::size_t i = 0; i < shaders.size(); ++i) {
    if (paired[i]) continue;
    const auto& shader = shaders[i];
    const std::string other(stage_name(shader.stage == ShaderStage::Vertex ? ShaderStage::Fragment
                                                                           : ShaderStage::Vertex));
    const auto& others = shader.stage == ShaderStage::Vertex ? fragments : vertices;
    std::string reason;
    if (others.empty()) {
      reason = "the file holds no " + other + " shader";
    } else if (shader.name.empty()) {
      reason = "the file holds " + std::to_string(others.size()) + " " + other +
               " shaders, and this one has no name to be paired by (name them alike, as "
               "VSHADER_SOURCE and FSHADER_SOURCE)";
    } else {
      const std::string stem = name_without_stage(shader.name);
      const auto& alike = by_stem[shader.stage == ShaderStage::Vertex ? 1 : 0][stem];
      const auto& same = by_stem[shader.stage == ShaderStage::Vertex ? 0 : 1][stem];
      if (alike.empty()) {
        reason = "no " + other + " shader in the file is named like '" + shader.name + "'";
      } else {
        reason = "the file's shaders named like '" + shader.name + "' are " +
                 std::to_string(same.size()) + " " + std::string(stage_name(shader.stage)) +
                 " and " + std::to_string(alike.size()) + " " + other +
                 " shaders: which go together cannot be told";
      }
    }
    pairing.unpaired.push_back({i, std::move(reason)});
  }
  return pairing;
}

}  // namespace shadecheck::sources
