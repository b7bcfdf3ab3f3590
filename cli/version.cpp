// `shadecheck --version`: what each library was built against and, where the process can ask
// it without side effects, what it runs with. A bug report needs both: a distribution update of
// a shared library changes the second without a rebuild.
#include <fmt/format.h>
#include <glm/detail/setup.hpp>
#include <glslang/Public/ShaderLang.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.h>

#include "cli/commands.h"
#include "runner/program_check.h"

// Package versions the top-level CMakeLists.txt reads with dpkg-query at configure time; a
// build elsewhere (no dpkg) says "unknown".
#ifndef SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION
#define SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION "unknown"
#endif
#ifndef SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION
#define SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION "unknown"
#endif
#ifndef SHADECHECK_MESA_PACKAGE_VERSION
#define SHADECHECK_MESA_PACKAGE_VERSION "unknown"
#endif
#ifndef SHADECHECK_OSMESA_PKGCONFIG_VERSION
#define SHADECHECK_OSMESA_PKGCONFIG_VERSION "unknown"
#endif

namespace shadecheck::cli {

namespace {

// Mesa says which version runs only through glGetString in a context, which the CLI process
// never makes (docs/architecture.md, "Processes"): one child makes an llvmpipe context and
// compiles a one-line shader (about 0.1 s), as every check does many times.
std::string mesa_running() {
  runner::ProgramCheckRequest probe;
  probe.vertex_source = "void main() { gl_Position = vec4(0.0); }\n";
  probe.vertex_file = "version-probe.vert";
  runner::IsolationLimits limits;
  limits.timeout_seconds = 10.0;
  const auto results = runner::compile_and_link(runner::BackendKind::Llvmpipe, {probe}, limits);
  if (results.empty() || results.front().gl_version.empty())
    return "unknown (no OSMesa context could be made)";
  const std::string& gl = results.front().gl_version;  // "4.5 (Compatibility Profile) Mesa 22.3.6"
  const auto at = gl.find("Mesa ");
  const std::string mesa =
      at == std::string::npos ? "unknown" : gl.substr(at + 5, gl.find(' ', at + 5) - (at + 5));
  return fmt::format("{} (GL_VERSION \"{}\", GL_RENDERER \"{}\")", mesa, gl,
                     results.front().renderer);
}

}  // namespace

std::string version_text() {
  const glslang::Version glslang_runtime = glslang::GetVersion();
  std::string text = fmt::format("shadecheck {}\n", SHADECHECK_VERSION);
  // glslang and SPIRV-Tools are static libraries in Debian 12: "runs with" is what was linked
  // in, asked of the library itself.
  text += fmt::format("  glslang      built against {}.{}.{}{}; runs with {}.{}.{}{} (static)\n",
                      GLSLANG_VERSION_MAJOR, GLSLANG_VERSION_MINOR, GLSLANG_VERSION_PATCH,
                      GLSLANG_VERSION_FLAVOR, glslang_runtime.major, glslang_runtime.minor,
                      glslang_runtime.patch, glslang_runtime.flavor);
  text += fmt::format("  SPIRV-Tools  built against package {}; runs with {} (static)\n",
                      SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION, spvSoftwareVersionString());
  // SPIRV-Cross 2021.01.15 has no version macro or function; only its package knows. Its
  // libraries are static (libspirv-cross-core.a), so what runs is what the package built.
  text += fmt::format(
      "  SPIRV-Cross  built against package {}; runs with the same (static; 2021.01.15 has no "
      "run-time version API)\n",
      SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION);
  // libOSMesa is shared: a distribution update changes what runs without a rebuild.
  text += fmt::format("  Mesa         built against package {} (OSMesa {}); runs with {}\n",
                      SHADECHECK_MESA_PACKAGE_VERSION, SHADECHECK_OSMESA_PKGCONFIG_VERSION,
                      mesa_running());
  // No final newline: CLI11 adds one after the version text.
  text +=
      fmt::format("  GLM          built against {}.{}.{}.{}; runs with the same (header-only)",
                  GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH, GLM_VERSION_REVISION);
  return text;
}

}  // namespace shadecheck::cli
