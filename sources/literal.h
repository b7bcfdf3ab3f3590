// The pieces every host parser shares: positions in the host file, and JavaScript's string
// literals decoded into the text they stand for, each byte mapped back to where it was written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sources/host_file.h"

namespace shadecheck::sources {

// Line and column of each byte offset of a host file.
class HostLines {
 public:
  explicit HostLines(std::string_view bytes);
  HostPosition at(std::size_t offset) const;

 private:
  std::vector<std::size_t> starts_;  // the offset of each line's first byte
};

// Builds a shader's text and its TextMap a byte at a time, starting a run wherever the host
// bytes stop following one another on one line.
class MappedText {
 public:
  explicit MappedText(const HostLines& lines, std::string_view host)
      : lines_(&lines), host_(host) {}
  // Appends bytes that stand for the host bytes from `host_offset` on (one for one).
  void copy(std::size_t host_offset, std::size_t length);
  // Appends `bytes`, all of them written at `host_offset` (an escape sequence, a separator).
  void put(std::string_view bytes, std::size_t host_offset);
  std::string_view host() const { return host_; }
  std::string& text() { return text_; }
  TextMap& map() { return map_; }

 private:
  void put_byte(char c, std::size_t host_offset, bool follows);

  const HostLines* lines_;
  std::string_view host_;
  std::string text_;
  TextMap map_;
  std::size_t last_host_ = std::string_view::npos;
};

// Appends the value of the literal body host[begin, end) (the part between the quotes or the
// backticks) as JavaScript reads it: escapes decoded, a backslash before a line break dropped,
// and in a template literal CR LF and CR read as LF.
void decode_literal(std::size_t begin, std::size_t end, bool template_literal, MappedText& out);

// Whether `text` holds a definition of main (`void main` followed by a parenthesis): what tells
// a GLSL shader from any other string.
bool defines_main(std::string_view text);

}  // namespace shadecheck::sources
