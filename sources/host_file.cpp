#include "sources/host_file.h"

#include "sources/html.h"
#include "sources/javascript.h"
#include "sources/literal.h"

namespace shadecheck::sources {

std::optional<HostKind> host_kind_from_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".js" || ext == ".mjs" || ext == ".cjs" || ext == ".jsx") return HostKind::JavaScript;
  if (ext == ".ts" || ext == ".mts" || ext == ".cts") return HostKind::TypeScript;
  if (ext == ".tsx") return HostKind::Tsx;
  if (ext == ".html" || ext == ".htm") return HostKind::Html;
  return std::nullopt;
}

Extraction extract_shaders(std::string_view bytes, HostKind kind) {
  Extraction out;
  const HostLines lines(bytes);
  if (kind == HostKind::Html) {
    extract_from_html(bytes, lines, out);
  } else {
    extract_from_script(bytes, 0, bytes.size(), kind, lines, out);
  }
  return out;
}

}  // namespace shadecheck::sources
