// The one diagnostic type. Every producer (glslang, the WebGL rules, spirv-val, SPIRV-Cross,
// the scene reader, the runner) is adapted into it once; every output format renders it.
#pragma once

#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace shadecheck {

enum class Severity { Note, Warning, Error };

std::string_view to_string(Severity severity);

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;     // as the user named it; empty for diagnostics about no file
  int line = 0;         // 1-based; 0 when not known
  int column = 0;       // 1-based; 0 when not known
  std::string rule;     // stable rule id, e.g. "webgl-reserved-prefix"
  std::string message;  // one line, no trailing period
  // The range the diagnostic is about, from (line, column) to just before (end_line,
  // end_column), as SARIF's regions end; 0 when it is only a point.
  int end_line = 0;
  int end_column = 0;
};

// `d` with its file, rule and message made valid UTF-8 (each bad byte as \xNN, see report/utf8.h).
// Diagnostics::add stores every diagnostic so, and every renderer renders through it, so that a
// diagnostic built by hand or changed through items() cannot carry invalid bytes into an output.
Diagnostic renderable(const Diagnostic& d);

// Calls render(d, index) for each diagnostic, made renderable. One whose rendering throws is
// rendered again as an error that says so, so that one diagnostic never costs a renderer the
// others; should that throw too, the diagnostic is left out.
template <class Render>
void render_each(const std::vector<Diagnostic>& items, Render&& render);

// A list of diagnostics with the counts a summary needs.
class Diagnostics {
 public:
  void add(Diagnostic d);
  void error(std::string file, int line, int column, std::string rule, std::string message);
  void warning(std::string file, int line, int column, std::string rule, std::string message);
  void append(const Diagnostics& other);

  const std::vector<Diagnostic>& items() const { return items_; }
  std::vector<Diagnostic>& items() { return items_; }
  int count(Severity severity) const;
  bool has_errors() const { return count(Severity::Error) > 0; }
  bool empty() const { return items_.empty(); }
  // Sorted by file, line, column, then insertion order, so output is deterministic.
  void sort();

 private:
  std::vector<Diagnostic> items_;
};

Diagnostic unrenderable(const Diagnostic& d, const std::exception& e);

template <class Render>
void render_each(const std::vector<Diagnostic>& items, Render&& render) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    try {
      render(renderable(items[i]), i);
    } catch (const std::exception& e) {
      try {
        render(unrenderable(items[i], e), i);
      } catch (const std::exception&) {  // nothing more can be said about it in this format
      }
    }
  }
}

}  // namespace shadecheck
