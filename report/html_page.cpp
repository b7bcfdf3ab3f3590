#include "report/html_page.h"

#include <bit>
#include <cstring>

#include <zlib.h>

#include "report/html_assets.h"

namespace shadecheck {

namespace {

// Replaces `marker` at or after `from` and returns where the inserted text ends, so that a later
// marker is never looked for inside text already put in (a program could be named "@SCRIPT@").
std::size_t replace_from(std::string& text, std::size_t from, std::string_view marker,
                         std::string_view with) {
  const auto at = text.find(marker, from);
  if (at == std::string::npos) return from;
  text.replace(at, marker.size(), with);
  return at + with.size();
}

}  // namespace

std::string escape_html(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_page(std::string_view title, const nlohmann::json& data,
                      const PageContext& context) {
  nlohmann::json doc = data;
  doc["title"] = std::string(title);
  doc["context"]["command_line"] = context.command_line;
  doc["context"]["version"] = context.version;
  // A program's name or a reason could hold "</script>" or "<!--", which would end or derail the
  // script element: '<' can stand only inside a JSON string, where "\u003c" means the same.
  const std::string dumped = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string json;
  json.reserve(dumped.size());
  for (char c : dumped) {
    if (c == '<')
      json += "\\u003c";
    else
      json += c;
  }
  std::string page = html_assets::k_page_html;
  // The markers stand in page.html in this order.
  std::size_t at = replace_from(page, 0, "@TITLE@", escape_html(title));
  at = replace_from(page, at, "@STYLE@", html_assets::k_page_css);
  at = replace_from(page, at, "@DATA@", json);
  replace_from(page, at, "@SCRIPT@", html_assets::k_page_js);
  return page;
}

std::string base64(const unsigned char* bytes, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (unsigned{bytes[i]} << 16) | (unsigned{bytes[i + 1]} << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < size) {
    const unsigned v =
        (unsigned{bytes[i]} << 16) | (i + 1 < size ? unsigned{bytes[i + 1]} << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string float_plane(const std::vector<float>& values) {
  static_assert(std::endian::native == std::endian::little,
                "the page reads the planes as little-endian float32");
  // Byte k of every value together, then byte k + 1: neighbouring pixels share their high bytes,
  // which deflate then takes as long runs (about ten times smaller than the floats as they are).
  const std::size_t n = values.size();
  std::vector<unsigned char> shuffled(n * sizeof(float));
  const auto* raw = reinterpret_cast<const unsigned char*>(values.data());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < sizeof(float); ++k)
      shuffled[k * n + i] = raw[i * sizeof(float) + k];
  uLongf packed_size = compressBound(static_cast<uLong>(shuffled.size()));
  std::vector<unsigned char> packed(packed_size);
  if (compress2(packed.data(), &packed_size, shuffled.data(), static_cast<uLong>(shuffled.size()),
                6) != Z_OK)
    return {};
  return base64(packed.data(), packed_size);
}

}  // namespace shadecheck
