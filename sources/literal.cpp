#include "sources/literal.h"

#include <algorithm>
#include <cstdint>

namespace shadecheck::sources {

HostLines::HostLines(std::string_view bytes) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] == '\n') starts_.push_back(i + 1);
  }
}

HostPosition HostLines::at(std::size_t offset) const {
  const auto next = std::upper_bound(starts_.begin(), starts_.end(), offset);
  const auto line = static_cast<std::size_t>(next - starts_.begin());  // >= 1: starts_[0] is 0
  return {static_cast<int>(line), static_cast<int>(offset - starts_[line - 1]) + 1};
}

void TextMap::append(std::size_t offset, HostPosition at) { runs_.push_back({offset, at}); }

HostPosition TextMap::at(std::size_t offset) const {
  if (runs_.empty()) return {};
  auto next = std::upper_bound(runs_.begin(), runs_.end(), offset,
                               [](std::size_t o, const HostRun& r) { return o < r.offset; });
  if (next == runs_.begin()) return runs_.front().at;
  const HostRun& run = *(next - 1);
  return {run.at.line, run.at.column + static_cast<int>(offset - run.offset)};
}

void MappedText::put_byte(char c, std::size_t host_offset, bool follows) {
  // A run goes on while each byte stands right after the previous one on the same host line.
  const bool same_run = follows && last_host_ != std::string_view::npos &&
                        host_offset == last_host_ + 1 && host_[last_host_] != '\n';
  if (!same_run) map_.append(text_.size(), lines_->at(host_offset));
  text_ += c;
  last_host_ = follows ? host_offset : std::string_view::npos;
}

void MappedText::copy(std::size_t host_offset, std::size_t length) {
  for (std::size_t i = 0; i < length; ++i) put_byte(host_[host_offset + i], host_offset + i, true);
}

void MappedText::put(std::string_view bytes, std::size_t host_offset) {
  for (const char c : bytes) put_byte(c, host_offset, false);
}

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string utf8(std::uint32_t cp) {
  std::string out;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return out;
}

// Reads `count` hex digits at host[at]; -1 when they are not there.
long hex_digits(std::string_view host, std::size_t at, std::size_t end, std::size_t count) {
  if (at + count > end) return -1;
  long value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const int digit = hex_value(host[at + i]);
    if (digit < 0) return -1;
    value = value * 16 + digit;
  }
  return value;
}

}  // namespace

void decode_literal(std::size_t begin, std::size_t end, bool template_literal, MappedText& out) {
  const std::string_view host = out.host();
  std::size_t i = begin;
  while (i < end) {
    const char c = host[i];
    if (c == '\r' && template_literal) {
      out.put("\n", i);
      i += (i + 1 < end && host[i + 1] == '\n') ? 2 : 1;
      continue;
    }
    if (c != '\\' || i + 1 >= end) {
      out.copy(i, 1);
      ++i;
      continue;
    }
    const std::size_t at = i;
    const char e = host[i + 1];
    i += 2;
    switch (e) {
      case 'n':
        out.put("\n", at);
        break;
      case 't':
        out.put("\t", at);
        break;
      case 'r':
        out.put("\r", at);
        break;
      case 'b':
        out.put("\b", at);
        break;
      case 'f':
        out.put("\f", at);
        break;
      case 'v':
        out.put("\v", at);
        break;
      case '0':
        out.put(std::string_view("\0", 1), at);
        break;
      case '\r':  // a line continuation: the break is not part of the value
        if (i < end && host[i] == '\n') ++i;
        break;
      case '\n':
        break;
      case 'x': {
        const long value = hex_digits(host, i, end, 2);
        if (value < 0) {
          out.copy(at + 1, 1);
        } else {
          out.put(utf8(static_cast<std::uint32_t>(value)), at);
          i += 2;
        }
        break;
      }
      case 'u': {
        long value = -1;
        if (i < end && host[i] == '{') {
          const std::size_t close = host.find('}', i);
          if (close != std::string_view::npos && close < end && close - i - 1 <= 6 &&
              close > i + 1) {
            value = hex_digits(host, i + 1, close, close - i - 1);
            if (value >= 0) i = close + 1;
          }
        } else {
          value = hex_digits(host, i, end, 4);
          if (value >= 0) i += 4;
        }
        if (value < 0 || value > 0x10FFFF) {
          out.copy(at + 1, 1);
        } else {
          out.put(utf8(static_cast<std::uint32_t>(value)), at);
        }
        break;
      }
      default:  // any other character stands for itself
        out.copy(at + 1, 1);
        break;
    }
  }
}

bool defines_main(std::string_view text) {
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  auto is_word = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  };
  for (std::size_t at = text.find("void"); at != std::string_view::npos;
       at = text.find("void", at + 1)) {
    if (at > 0 && is_word(text[at - 1])) continue;
    std::size_t i = at + 4;
    if (i >= text.size() || !is_space(text[i])) continue;
    while (i < text.size() && is_space(text[i])) ++i;
    if (text.substr(i, 4) != "main") continue;
    i += 4;
    while (i < text.size() && is_space(text[i])) ++i;
    if (i < text.size() && text[i] == '(') return true;
  }
  return false;
}

}  // namespace shadecheck::sources
