#include "report/diagnostic_wire.h"

#include <cstdint>
#include <cstring>

namespace shadecheck {

namespace {

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
bool take(std::string_view& in, T& value) {
  if (in.size() < sizeof value) return false;
  std::memcpy(&value, in.data(), sizeof value);
  in.remove_prefix(sizeof value);
  return true;
}

}  // namespace

void encode_string(std::string_view text, std::string& out) {
  put<std::uint64_t>(out, text.size());
  out.append(text);
}

std::optional<std::string> decode_string(std::string_view& in) {
  std::uint64_t size = 0;
  if (!take(in, size) || in.size() < size) return std::nullopt;
  std::string text(in.substr(0, size));
  in.remove_prefix(size);
  return text;
}

std::string encode_result(std::string_view text, const Diagnostics& diags) {
  std::string out;
  encode_string(text, out);
  encode_diagnostics(diags, out);
  return out;
}

std::optional<WorkerResult> decode_result(std::string_view bytes) {
  auto text = decode_string(bytes);
  auto diags = text ? decode_diagnostics(bytes) : std::nullopt;
  if (!diags) return std::nullopt;
  return WorkerResult{std::move(*text), std::move(*diags)};
}

void encode_diagnostics(const Diagnostics& diags, std::string& out) {
  put<std::uint64_t>(out, diags.items().size());
  for (const Diagnostic& d : diags.items()) {
    put<std::int32_t>(out, static_cast<std::int32_t>(d.severity));
    put<std::int32_t>(out, d.line);
    put<std::int32_t>(out, d.column);
    put<std::int32_t>(out, d.end_line);
    put<std::int32_t>(out, d.end_column);
    encode_string(d.file, out);
    encode_string(d.rule, out);
    encode_string(d.message, out);
  }
}

std::optional<Diagnostics> decode_diagnostics(std::string_view& in) {
  std::uint64_t count = 0;
  if (!take(in, count)) return std::nullopt;
  Diagnostics diags;
  for (std::uint64_t i = 0; i < count; ++i) {
    std::int32_t severity = 0, line = 0, column = 0, end_line = 0, end_column = 0;
    if (!take(in, severity) || !take(in, line) || !take(in, column) || !take(in, end_line) ||
        !take(in, end_column))
      return std::nullopt;
    if (severity < static_cast<std::int32_t>(Severity::Note) ||
        severity > static_cast<std::int32_t>(Severity::Error))
      return std::nullopt;
    auto file = decode_string(in);
    auto rule = file ? decode_string(in) : std::nullopt;
    auto message = rule ? decode_string(in) : std::nullopt;
    if (!message) return std::nullopt;
    diags.add({static_cast<Severity>(severity), std::move(*file), line, column, std::move(*rule),
               std::move(*message), end_line, end_column});
  }
  return diags;
}

}  // namespace shadecheck
