#include "cli/streamed_document.h"

#include "report/render.h"

namespace shadecheck::cli {

namespace {

constexpr std::string_view kMarker = "\"shadecheck-streamed-array\"";

// The text before and after the placeholder in the skeleton's dump.
std::pair<std::string, std::string> split(const nlohmann::json& skeleton) {
  const std::string text = dump_json(skeleton, 2);
  const auto at = text.find(kMarker);
  if (at == std::string::npos) return {text, ""};
  return {text.substr(0, at), text.substr(at + kMarker.size())};
}

}  // namespace

const nlohmann::json& StreamedDocument::placeholder() {
  static const nlohmann::json value = "shadecheck-streamed-array";
  return value;
}

StreamedDocument::StreamedDocument(std::ostream& out, const nlohmann::json& skeleton) : out_(out) {
  const std::string before = split(skeleton).first;
  const auto line = before.rfind('\n');
  const auto start = line == std::string::npos ? 0 : line + 1;
  indent_ = before.substr(start, before.find_first_not_of(' ', start) - start);
  out_ << before << '[';
}

void StreamedDocument::add(const nlohmann::json& element) {
  const std::string inner = indent_ + "  ";
  std::string text = dump_json(element, 2);
  std::string indented = inner;
  for (char c : text) {
    indented += c;
    if (c == '\n') indented += inner;
  }
  out_ << (empty_ ? "\n" : ",\n") << indented;
  empty_ = false;
}

void StreamedDocument::finish(const nlohmann::json& skeleton) {
  if (!empty_) out_ << '\n' << indent_;
  out_ << ']' << split(skeleton).second << '\n';
  out_.flush();
}

}  // namespace shadecheck::cli
