// Private to runner/: GL object ownership, error checks, compile/link with the driver's logs
// turned into diagnostics, and the program's active inputs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "report/diagnostic.h"
#include "runner/gl/gl_api.h"

namespace shadecheck::runner::gl {

// Owns every GL name made during one draw and deletes them all (after unbinding) when it goes
// out of scope, on success and on every early return alike, so nothing leaks across draws.
class Objects {
 public:
  explicit Objects(const Api& api) : api_(api) {}
  ~Objects();
  Objects(const Objects&) = delete;
  Objects& operator=(const Objects&) = delete;

  GLuint shader(GLenum type);
  GLuint program();
  GLuint buffer();
  GLuint vertex_array();
  GLuint framebuffer();
  GLuint renderbuffer();
  GLuint query();
  GLuint texture();

 private:
  const Api& api_;
  std::vector<GLuint> shaders_, programs_, buffers_, vertex_arrays_, framebuffers_, renderbuffers_,
      queries_, textures_;
};

// Drains glGetError; each pending error becomes a "backend-gl-error" naming the step.
// Returns true when there was none.
bool check(const Api& api, Diagnostics& diagnostics, std::string_view step);

// Compiles `source` into `shader`. The driver's log lines ("0:3(12): error: ...") become
// "backend-compile" diagnostics at that line and column of `file`; warnings stay warnings.
bool compile(const Api& api, GLuint shader, const std::string& source, const std::string& file,
             Diagnostics& diagnostics);

// Links; returns the info log through `log` and whether it linked.
bool link(const Api& api, GLuint program, std::string& log);

// One "backend-link" error per log line (or one saying the log was empty).
void report_link_log(const std::string& log, std::string_view rule, std::string_view prefix,
                     Diagnostics& diagnostics);

struct ActiveInput {
  std::string name;  // array uniforms without their "[0]"
  GLenum type = 0;
  GLint size = 1;  // array length
  GLint location = -1;
};

std::vector<ActiveInput> active_attributes(const Api& api, GLuint program);
std::vector<ActiveInput> active_uniforms(const Api& api, GLuint program);

// A small program of our own (the canaries): compile both stages and link, errors to
// `diagnostics` under rule "backend-canary". Returns 0 on failure.
GLuint build_program(const Api& api, Objects& objects, const std::string& vertex_source,
                     const std::string& fragment_source, Diagnostics& diagnostics);

}  // namespace shadecheck::runner::gl
