// sources::extract_shaders on one input as JavaScript, TypeScript, TSX or HTML (the first byte
// picks which), then the invariants of what it found: every mapped position lies in the input,
// and the excerpt under a diagnostic at each shader's start renders.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "report/render.h"
#include "sources/host_file.h"

using namespace shadecheck;

namespace {

int lines_of(std::string_view text) {
  int lines = 1;
  for (const char c : text) lines += c == '\n';
  return lines;
}

void expect_inside(const sources::HostPosition& at, int lines) {
  if (at.line < 1 || at.line > lines || at.column < 1) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr sources::HostKind kKinds[] = {sources::HostKind::JavaScript,
                                          sources::HostKind::TypeScript, sources::HostKind::Tsx,
                                          sources::HostKind::Html};
  const auto kind = kKinds[data[0] % 4];
  const std::string_view host(reinterpret_cast<const char*>(data) + 1, size - 1);
  const sources::Extraction found = sources::extract_shaders(host, kind);
  const int lines = lines_of(host);
  Diagnostics diags;
  for (const auto& shader : found.shaders) {
    expect_inside(shader.start, lines);
    for (std::size_t i = 0; i < shader.text.size(); ++i) expect_inside(shader.map.at(i), lines);
    diags.add({Severity::Warning, "host", shader.start.line, shader.start.column, "fuzz", "at"});
  }
  for (const auto& skipped : found.skipped) expect_inside(skipped.at, lines);
  for (const auto& problem : found.problems) expect_inside(problem.at, lines);
  SourceTexts texts([&](const std::string&) { return std::string(host); });
  std::ostringstream out;
  render_text(diags, out, texts);
  return 0;
}
