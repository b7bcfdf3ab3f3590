#include "sources/stage.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace shadecheck::sources {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// vsSource -> vs, source; VSHADER_SOURCE -> vshader, source; shader-vs -> shader, vs.
std::vector<std::string> words_of(std::string_view name) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(lower(word));
    word.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    const bool upper_after_lower =
        std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]));
    if (upper_after_lower) flush();
    word += static_cast<char>(c);
  }
  flush();
  return words;
}

bool any_of_words(const std::vector<std::string>& words, std::initializer_list<const char*> set) {
  return std::any_of(words.begin(), words.end(), [&](const std::string& w) {
    return std::any_of(set.begin(), set.end(), [&](const char* s) { return w == s; });
  });
}

std::optional<ShaderStage> one_of(bool vertex, bool fragment) {
  if (vertex == fragment) return std::nullopt;
  return vertex ? ShaderStage::Vertex : ShaderStage::Fragment;
}

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Whether `name` stands in `text` as a whole identifier followed (after spaces) by `=` or `[`
// (a write), not `==`.
bool writes(std::string_view text, std::string_view name) {
  for (std::size_t at = text.find(name); at != std::string_view::npos;
       at = text.find(name, at + 1)) {
    if (at > 0 && is_word_char(text[at - 1])) continue;
    std::size_t i = at + name.size();
    if (i < text.size() && is_word_char(text[i])) continue;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (i < text.size() && text[i] == '[') return true;
    if (i < text.size() && text[i] == '=' && (i + 1 >= text.size() || text[i + 1] != '='))
      return true;
    if (i + 1 < text.size() && std::string_view("+-*/").find(text[i]) != std::string_view::npos &&
        text[i + 1] == '=')
      return true;
  }
  return false;
}

}  // namespace

std::optional<ShaderStage> stage_from_name(std::string_view name) {
  const std::string whole = lower(name);
  const bool vertex_whole =
      whole.find("vertex") != std::string::npos || whole.find("vshader") != std::string::npos;
  const bool fragment_whole = whole.find("fragment") != std::string::npos ||
                              whole.find("fshader") != std::string::npos ||
                              whole.find("pixel") != std::string::npos;
  if (vertex_whole || fragment_whole) return one_of(vertex_whole, fragment_whole);
  const auto words = words_of(name);
  return one_of(any_of_words(words, {"vs", "vert", "vsh", "vsrc"}),
                any_of_words(words, {"fs", "frag", "fsh", "fsrc", "ps"}));
}

std::optional<Marker> parse_marker(std::string_view comment) {
  std::string_view body = comment;
  if (body.starts_with("//")) {
    body.remove_prefix(2);
  } else if (body.starts_with("/*")) {
    body.remove_prefix(2);
    if (body.ends_with("*/")) body.remove_suffix(2);
  } else {
    return std::nullopt;
  }
  const auto words = words_of(body);
  if (words.empty() || words[0] != "glsl") return std::nullopt;
  if (words.size() == 1) return Marker{};
  if (words.size() > 2) return std::nullopt;  // prose that happens to start with "glsl"
  const std::string& w = words[1];
  if (w == "vertex" || w == "vert" || w == "vs") return Marker{ShaderStage::Vertex};
  if (w == "fragment" || w == "frag" || w == "fs") return Marker{ShaderStage::Fragment};
  return std::nullopt;
}

std::optional<std::optional<ShaderStage>> stage_from_script_type(std::string_view type) {
  const std::string t = lower(type);
  if (t.find("shader") == std::string::npos && t.find("glsl") == std::string::npos)
    return std::nullopt;
  const auto words = words_of(t);
  return one_of(any_of_words(words, {"vertex", "vert", "vs"}),
                any_of_words(words, {"fragment", "frag", "fs"}));
}

bool is_javascript_type(std::string_view type) {
  std::string t = lower(type);
  t.erase(0, t.find_first_not_of(" \t\n\r\f"));
  t.erase(t.find_last_not_of(" \t\n\r\f") + 1);
  if (const auto semicolon = t.find(';'); semicolon != std::string::npos) t.resize(semicolon);
  return t.empty() || t == "module" || t == "text/javascript" || t == "application/javascript" ||
         t == "text/ecmascript" || t == "application/ecmascript" || t == "text/jsx" ||
         t == "text/babel";
}

std::optional<ShaderStage> stage_from_outputs(std::string_view text) {
  return one_of(writes(text, "gl_Position"),
                writes(text, "gl_FragColor") || writes(text, "gl_FragData"));
}

}  // namespace shadecheck::sources
