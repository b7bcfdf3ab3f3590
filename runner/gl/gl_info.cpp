// What the context claims (strings, subpixel bits, precision formats) and what it does
// (canary shaders measuring the mantissa each precision really gets).
#include <cmath>
#include <cstdio>
#include <string>

#include "runner/gl/gl_backend.h"

namespace shadecheck::runner::gl {

namespace {

std::string string_of(const Api& api, GLenum name) {
  const GLubyte* s = api.GetString(name);
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

PrecisionFormat precision_format(const Api& api, GLenum stage, GLenum precision) {
  GLint range[2] = {0, 0};
  GLint bits = 0;
  api.GetShaderPrecisionFormat(stage, precision, range, &bits);
  PrecisionFormat format;
  // Before GL 4.1 the query needs ARB_ES2_compatibility; without it, it raises an error.
  format.queried = api.GetError() == GL_NO_ERROR;
  if (format.queried) {
    format.range_min = range[0];
    format.range_max = range[1];
    format.precision = bits;
  }
  return format;
}

// The canaries compute 1 + 2^-k from three uniforms (one, one again, and 2^-k), so the driver
// cannot fold the sum or the comparison, and write only a 0/1 flag, which survives any output
// precision. The vertex variant computes in the vertex shader and passes the flag down. They are
// written in the GLSL ES version of the program drawn: a driver may lower mediump in one
// version's front end and not in the other's, so the measurement must be of the same one.
struct CanaryDialect {
  const char* version;    // the #version line
  const char* attribute;  // the vertex input qualifier
  const char* out;        // the vertex output qualifier
  const char* in;         // the fragment input qualifier
  const char* output;     // the declared fragment output, or nothing for gl_FragColor
  const char* colour;     // what the fragment stage assigns its colour to
};

CanaryDialect dialect(int glsl_es_version) {
  if (glsl_es_version == 300)
    return {"#version 300 es\n", "in", "out", "in", "layout(location = 0) out vec4 o_colour;\n",
            "o_colour"};
  return {"#version 100\n", "attribute", "varying", "varying", "", "gl_FragColor"};
}

std::string vertex_canary(const CanaryDialect& d, const char* precision) {
  return std::string(d.version) + "precision " + precision + " float;\n" + d.attribute +
         " vec4 a_position;\n"
         "uniform float u_one;\nuniform float u_two;\nuniform float u_eps;\n" +
         d.out +
         " float v_flag;\n"
         "void main() {\n"
         "  float s = u_one + u_eps;\n"
         "  v_flag = s > u_two ? 1.0 : 0.0;\n"
         "  gl_Position = a_position;\n"
         "}\n";
}

std::string vertex_canary_fragment(const CanaryDialect& d) {
  return std::string(d.version) + "precision mediump float;\n" + d.in + " float v_flag;\n" +
         d.output + "void main() { " + d.colour + " = vec4(v_flag, 0.0, 0.0, 1.0); }\n";
}

std::string fragment_canary_vertex(const CanaryDialect& d) {
  return std::string(d.version) + d.attribute +
         " vec4 a_position;\nvoid main() { gl_Position = a_position; }\n";
}

std::string fragment_canary(const CanaryDialect& d, const char* precision) {
  return std::string(d.version) + "precision " + precision + " float;\n" +
         "uniform float u_one;\nuniform float u_two;\nuniform float u_eps;\n" + d.output +
         "void main() {\n"
         "  float s = u_one + u_eps;\n"
         "  " +
         d.colour +
         " = vec4(s > u_two ? 1.0 : 0.0, 0.0, 0.0, 1.0);\n"
         "}\n";
}

// Largest k in 8..24 for which 1 + 2^-k > 1 held (and for every smaller k); 7 if k = 8 failed.
int measure(const Api& api, const std::string& vertex_source, const std::string& fragment_source,
            Diagnostics& diagnostics) {
  Objects objects(api);
  const GLuint program = build_program(api, objects, vertex_source, fragment_source, diagnostics);
  if (program == 0) return -1;
  if (!make_float_target(api, objects, 1, 1, false, diagnostics)) return -1;
  api.Disable(GL_DEPTH_TEST);
  api.ClearColor(0.0F, 0.0F, 0.0F, 0.0F);
  api.UseProgram(program);
  const GLfloat one = 1.0F;
  api.Uniform1fv(api.GetUniformLocation(program, "u_one"), 1, &one);
  api.Uniform1fv(api.GetUniformLocation(program, "u_two"), 1, &one);
  const GLint eps_location = api.GetUniformLocation(program, "u_eps");

  static const GLfloat kQuad[] = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1};
  api.BindVertexArray(objects.vertex_array());
  api.BindBuffer(GL_ARRAY_BUFFER, objects.buffer());
  api.BufferData(GL_ARRAY_BUFFER, sizeof kQuad, kQuad, GL_STATIC_DRAW);
  const GLint position = api.GetAttribLocation(program, "a_position");
  if (position < 0) return -1;
  api.VertexAttribPointer(static_cast<GLuint>(position), 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  api.EnableVertexAttribArray(static_cast<GLuint>(position));

  int bits = 7;
  for (int k = 8; k <= 24; ++k) {
    const GLfloat eps = std::ldexp(1.0F, -k);
    api.Uniform1fv(eps_location, 1, &eps);
    api.Clear(GL_COLOR_BUFFER_BIT);
    api.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    GLfloat pixel[4] = {0, 0, 0, 0};
    api.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, pixel);
    if (!check(api, diagnostics, "drawing a precision canary")) return -1;
    if (pixel[3] < 0.5F) return -1;  // the quad was not drawn at all: no measurement
    if (pixel[0] < 0.5F) break;
    bits = k;
  }
  return bits;
}

StagePrecision stage_precision(const Api& api, GLenum stage, int glsl_es_version,
                               Diagnostics& diagnostics) {
  StagePrecision p;
  p.low_float = precision_format(api, stage, GL_LOW_FLOAT);
  p.medium_float = precision_format(api, stage, GL_MEDIUM_FLOAT);
  p.high_float = precision_format(api, stage, GL_HIGH_FLOAT);
  const bool vertex = stage == GL_VERTEX_SHADER;
  const CanaryDialect d = dialect(glsl_es_version);
  auto run = [&](const char* precision) {
    return vertex
               ? measure(api, vertex_canary(d, precision), vertex_canary_fragment(d), diagnostics)
               : measure(api, fragment_canary_vertex(d), fragment_canary(d, precision),
                         diagnostics);
  };
  p.lowp_mantissa_bits = run("lowp");
  p.mediump_mantissa_bits = run("mediump");
  p.highp_mantissa_bits = run("highp");
  return p;
}

bool has_extension(const Api& api, std::string_view wanted) {
  // glGetStringi lists the extensions from GL 3.0 on, in every profile; the single string of
  // GL_EXTENSIONS is what older compatibility contexts have.
  GLint count = 0;
  api.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  if (api.GetError() == GL_NO_ERROR && count > 0 && api.GetStringi != nullptr) {
    for (GLint i = 0; i < count; ++i) {
      const GLubyte* name = api.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
      if (name != nullptr && reinterpret_cast<const char*>(name) == wanted) return true;
    }
    return false;
  }
  const std::string all = string_of(api, GL_EXTENSIONS);
  while (api.GetError() != GL_NO_ERROR) {
  }
  for (std::size_t at = all.find(wanted); at != std::string::npos; at = all.find(wanted, at + 1)) {
    const std::size_t end = at + wanted.size();
    if ((at == 0 || all[at - 1] == ' ') && (end == all.size() || all[end] == ' ')) return true;
  }
  return false;
}

}  // namespace

Es300Support es300_support(const Api& api) {
  const std::string version = string_of(api, GL_VERSION);
  int major = 0, minor = 0;
  const bool es = version.starts_with("OpenGL ES ");
  std::sscanf(version.c_str() + (es ? 10 : 0), "%d.%d", &major, &minor);
  std::string claim;
  if (es && major >= 3)
    claim = "an OpenGL ES " + std::to_string(major) + "." + std::to_string(minor) + " context";
  else if (has_extension(api, "GL_ARB_ES3_compatibility"))
    claim = "GL_ARB_ES3_compatibility";
  else if (!es && major * 10 + minor >= 43)  // 4.3 made ES 3.0 compatibility core
    claim = "OpenGL " + version.substr(0, 3);
  // What decides is whether the driver builds a program of that version: a claim without it (or
  // the reverse) would draw a verdict from a string rather than from the driver. The link counts
  // too: Mesa's disk cache can answer a compile with a source it once compiled where it was valid,
  // and only the link then fails.
  Objects objects(api);
  Diagnostics log;
  const bool compiles =
      build_program(api, objects, "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n",
                    "#version 300 es\nprecision mediump float;\nout vec4 o_colour;\n"
                    "void main() { o_colour = vec4(0.0); }\n",
                    log) != 0;
  while (api.GetError() != GL_NO_ERROR) {
  }
  const std::string context = "the context (" + std::string(es ? "" : "OpenGL ") + version + ")";
  if (compiles) return {true, claim.empty() ? context + " compiles it without claiming it" : claim};
  return {false, context +
                     (claim.empty() ? " lacks GL_ARB_ES3_compatibility, is neither OpenGL "
                                      "4.3 nor OpenGL ES 3.0,"
                                    : " claims " + claim + " but") +
                     " and does not compile #version 300 es"};
}

BackendInfo query_info(const Api& api, BackendKind kind, int glsl_es_version,
                       Diagnostics& diagnostics) {
  BackendInfo info;
  info.kind = kind;
  info.renderer = string_of(api, GL_RENDERER);
  info.version = string_of(api, GL_VERSION);
  info.vendor = string_of(api, GL_VENDOR);
  info.shading_language_version = string_of(api, GL_SHADING_LANGUAGE_VERSION);
  api.GetIntegerv(GL_SUBPIXEL_BITS, &info.subpixel_bits);
  api.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.max_renderbuffer_size);
  check(api, diagnostics, "querying the context");
  const Es300Support es300 = es300_support(api);
  info.compiles_es300 = es300.supported;
  info.es300_support = es300.evidence;
  info.glsl_es_version = glsl_es_version == 300 ? 300 : 100;
  // A context that cannot compile the program's version draws nothing (the draw says so), and
  // its canaries could not run either: nothing to measure.
  if (info.glsl_es_version == 300 && !info.compiles_es300) return info;

  // A canary that cannot run leaves -1 in its place; the backend itself is still usable, so
  // its complaints are warnings.
  Diagnostics canary;
  info.vertex = stage_precision(api, GL_VERTEX_SHADER, info.glsl_es_version, canary);
  info.fragment = stage_precision(api, GL_FRAGMENT_SHADER, info.glsl_es_version, canary);
  for (Diagnostic& d : canary.items()) {
    d.severity = Severity::Warning;
    d.rule = "backend-canary";
  }
  diagnostics.append(canary);
  return info;
}

}  // namespace shadecheck::runner::gl
