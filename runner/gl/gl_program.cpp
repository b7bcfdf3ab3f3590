#include "runner/gl/gl_program.h"

#include <charconv>

#include "runner/draw_request.h"

namespace shadecheck::runner::gl {

Objects::~Objects() {
  // Unbind first so that the deletes free the objects now rather than when unbound later.
  api_.UseProgram(0);
  api_.BindVertexArray(0);
  api_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  api_.BindRenderbuffer(GL_RENDERBUFFER, 0);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  api_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  api_.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  api_.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  for (GLuint p : programs_) api_.DeleteProgram(p);
  for (GLuint s : shaders_) api_.DeleteShader(s);
  auto n = [](const std::vector<GLuint>& v) { return static_cast<GLsizei>(v.size()); };
  if (!buffers_.empty()) api_.DeleteBuffers(n(buffers_), buffers_.data());
  if (!vertex_arrays_.empty()) api_.DeleteVertexArrays(n(vertex_arrays_), vertex_arrays_.data());
  if (!framebuffers_.empty()) api_.DeleteFramebuffers(n(framebuffers_), framebuffers_.data());
  if (!renderbuffers_.empty()) api_.DeleteRenderbuffers(n(renderbuffers_), renderbuffers_.data());
  if (!queries_.empty()) api_.DeleteQueries(n(queries_), queries_.data());
  if (!textures_.empty()) {
    for (int unit = 0; unit < kMaxTextureUnits; ++unit) {
      api_.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      api_.BindTexture(GL_TEXTURE_2D, 0);
      api_.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
    }
    api_.ActiveTexture(GL_TEXTURE0);
    api_.DeleteTextures(n(textures_), textures_.data());
  }
  while (api_.GetError() != GL_NO_ERROR) {
  }
}

GLuint Objects::shader(GLenum type) {
  const GLuint s = api_.CreateShader(type);
  if (s != 0) shaders_.push_back(s);
  return s;
}

GLuint Objects::program() {
  const GLuint p = api_.CreateProgram();
  if (p != 0) programs_.push_back(p);
  return p;
}

#define SHADECHECK_GEN(method, list, gen) \
  GLuint Objects::method() {              \
    GLuint name = 0;                      \
    api_.gen(1, &name);                   \
    if (name != 0) list.push_back(name);  \
    return name;                          \
  }
SHADECHECK_GEN(buffer, buffers_, GenBuffers)
SHADECHECK_GEN(vertex_array, vertex_arrays_, GenVertexArrays)
SHADECHECK_GEN(framebuffer, framebuffers_, GenFramebuffers)
SHADECHECK_GEN(renderbuffer, renderbuffers_, GenRenderbuffers)
SHADECHECK_GEN(query, queries_, GenQueries)
SHADECHECK_GEN(texture, textures_, GenTextures)
#undef SHADECHECK_GEN

bool check(const Api& api, Diagnostics& diagnostics, std::string_view step) {
  bool ok = true;
  // Bounded: a lost context can report errors forever.
  for (int i = 0; i < 16; ++i) {
    const GLenum error = api.GetError();
    if (error == GL_NO_ERROR) break;
    diagnostics.error("", 0, 0, "backend-gl-error",
                      error_name(error) + " after " + std::string(step));
    ok = false;
  }
  return ok;
}

namespace {

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
    if (!line.empty()) lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

int parse_int(std::string_view& s) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{}) return -1;
  s.remove_prefix(static_cast<std::size_t>(ptr - s.data()));
  return value;
}

// Mesa's GLSL compiler writes "SOURCE:LINE(COLUMN): error: MESSAGE".
bool parse_mesa_line(std::string_view line, int& out_line, int& out_column, bool& is_error,
                     std::string& message) {
  std::string_view s = line;
  if (parse_int(s) < 0 || s.empty() || s.front() != ':') return false;
  s.remove_prefix(1);
  const int l = parse_int(s);
  if (l < 0 || s.empty() || s.front() != '(') return false;
  s.remove_prefix(1);
  const int c = parse_int(s);
  if (c < 0 || !s.starts_with("): ")) return false;
  s.remove_prefix(3);
  if (s.starts_with("error: ")) {
    is_error = true;
    s.remove_prefix(7);
  } else if (s.starts_with("warning: ")) {
    is_error = false;
    s.remove_prefix(9);
  } else {
    return false;
  }
  out_line = l;
  out_column = c;
  message = std::string(s);
  return true;
}

std::string info_log(const Api& api, GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    api.GetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    api.GetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  if (is_program)
    api.GetProgramInfoLog(object, length, &written, log.data());
  else
    api.GetShaderInfoLog(object, length, &written, log.data());
  log.resize(static_cast<std::size_t>(written));
  return log;
}

}  // namespace

bool compile(const Api& api, GLuint shader, const std::string& source, const std::string& file,
             Diagnostics& diagnostics) {
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  api.ShaderSource(shader, 1, &text, &length);
  api.CompileShader(shader);
  GLint status = GL_FALSE;
  api.GetShaderiv(shader, GL_COMPILE_STATUS, &status);
  const bool ok = status == GL_TRUE;
  bool reported_error = false;
  const std::string log = info_log(api, shader, false);  // outlives the views into it
  for (std::string_view line : lines_of(log)) {
    int l = 0, c = 0;
    bool is_error = !ok;
    std::string message;
    if (!parse_mesa_line(line, l, c, is_error, message)) message = std::string(line);
    Diagnostic d{is_error ? Severity::Error : Severity::Warning,
                 file,
                 l,
                 c,
                 "backend-compile",
                 "driver: " + message};
    reported_error = reported_error || is_error;
    diagnostics.add(std::move(d));
  }
  if (!ok && !reported_error)
    diagnostics.error(file, 0, 0, "backend-compile",
                      "the driver rejected the shader without an error line");
  return ok;
}

bool link(const Api& api, GLuint program, std::string& log) {
  api.LinkProgram(program);
  GLint status = GL_FALSE;
  api.GetProgramiv(program, GL_LINK_STATUS, &status);
  log = info_log(api, program, true);
  return status == GL_TRUE;
}

void report_link_log(const std::string& log, std::string_view rule, std::string_view prefix,
                     Diagnostics& diagnostics) {
  const auto lines = lines_of(log);
  if (lines.empty())
    diagnostics.error("", 0, 0, std::string(rule),
                      std::string(prefix) + "(the driver gave no log)");
  for (std::string_view line : lines)
    diagnostics.error("", 0, 0, std::string(rule), std::string(prefix) + std::string(line));
}

namespace {

std::vector<ActiveInput> active(const Api& api, GLuint program, bool uniforms) {
  GLint count = 0, max_length = 0;
  api.GetProgramiv(program, uniforms ? GL_ACTIVE_UNIFORMS : GL_ACTIVE_ATTRIBUTES, &count);
  api.GetProgramiv(program,
                   uniforms ? GL_ACTIVE_UNIFORM_MAX_LENGTH : GL_ACTIVE_ATTRIBUTE_MAX_LENGTH,
                   &max_length);
  std::vector<ActiveInput> inputs;
  std::string name(static_cast<std::size_t>(max_length) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    ActiveInput input;
    const auto index = static_cast<GLuint>(i);
    const auto capacity = static_cast<GLsizei>(name.size());
    if (uniforms)
      api.GetActiveUniform(program, index, capacity, &length, &input.size, &input.type,
                           name.data());
    else
      api.GetActiveAttrib(program, index, capacity, &length, &input.size, &input.type, name.data());
    input.name.assign(name.data(), static_cast<std::size_t>(length));
    // Built-ins (gl_VertexID, gl_ModelViewMatrix...) are not the host's to supply.
    if (input.name.starts_with("gl_")) continue;
    input.location = uniforms ? api.GetUniformLocation(program, input.name.c_str())
                              : api.GetAttribLocation(program, input.name.c_str());
    if (input.name.ends_with("[0]")) input.name.resize(input.name.size() - 3);
    inputs.push_back(std::move(input));
  }
  return inputs;
}

}  // namespace

std::vector<ActiveInput> active_attributes(const Api& api, GLuint program) {
  return active(api, program, false);
}
std::vector<ActiveInput> active_uniforms(const Api& api, GLuint program) {
  return active(api, program, true);
}

GLuint build_program(const Api& api, Objects& objects, const std::string& vertex_source,
                     const std::string& fragment_source, Diagnostics& diagnostics) {
  const GLuint vs = objects.shader(GL_VERTEX_SHADER);
  const GLuint fs = objects.shader(GL_FRAGMENT_SHADER);
  const GLuint program = objects.program();
  Diagnostics local;
  if (!compile(api, vs, vertex_source, "<canary.vert>", local) ||
      !compile(api, fs, fragment_source, "<canary.frag>", local)) {
    for (Diagnostic& d : local.items()) d.rule = "backend-canary";
    diagnostics.append(local);
    return 0;
  }
  api.AttachShader(program, vs);
  api.AttachShader(program, fs);
  std::string log;
  if (!link(api, program, log)) {
    report_link_log(log, "backend-canary", "canary link: ", diagnostics);
    return 0;
  }
  return program;
}

}  // namespace shadecheck::runner::gl
