// The driver check: every chapter program, ported to every target, compiles and links on
// llvmpipe in a context of the target's version (runner::compile_and_link, in a child), and
// the context is what it claims: core for 3.30 and 4.50. Also which ports softpipe, the second
// backend, can take, since drawing a port on both backends needs that.
#include <gtest/gtest.h>

#include "chapter.h"
#include "runner/program_check.h"

namespace shadecheck::test {
namespace {

using validator::PortTarget;
using validator::Stage;

runner::ProgramCheckRequest request_for(const validator::PortedProgram& program) {
  const auto need = validator::gl_context_for(program.vertex.target);
  runner::ProgramCheckRequest r;
  r.profile = need.core ? runner::GlProfile::Core : runner::GlProfile::Compatibility;
  r.major_version = need.major;
  r.minor_version = need.minor;
  r.vertex_source = program.vertex.text;
  r.fragment_source = program.fragment.text;
  r.vertex_file = program.vertex.path;
  r.fragment_file = program.fragment.path;
  return r;
}

// Every (target, program) port, as requests in all_port_cases() order.
std::vector<runner::ProgramCheckRequest> all_ports() {
  std::vector<runner::ProgramCheckRequest> requests;
  for (const auto& [target, stem] : all_port_cases()) {
    Diagnostics diags;
    validator::PortOptions options;
    options.target = target;
    const auto program =
        validator::port_program(load_chapter_shader(stem, Stage::Vertex),
                                load_chapter_shader(stem, Stage::Fragment), options, diags);
    EXPECT_TRUE(program.has_value()) << stem;
    if (program) requests.push_back(request_for(*program));
  }
  return requests;
}

runner::IsolationLimits batch() {
  runner::IsolationLimits limits;
  limits.timeout_seconds = 20.0;
  limits.requests_per_child = 1000;
  return limits;
}

std::string messages(const Diagnostics& diags) {
  std::string all;
  for (const auto& d : diags.items())
    all += d.file + ":" + std::to_string(d.line) + ": " + d.message + " [" + d.rule + "]\n";
  return all;
}

TEST(PortDriver, EveryPortLinksOnLlvmpipeInItsContext) {
  const auto requests = all_ports();
  const auto cases = all_port_cases();
  ASSERT_EQ(requests.size(), cases.size());
  const auto results = runner::compile_and_link(runner::BackendKind::Llvmpipe, requests, batch());
  ASSERT_EQ(results.size(), requests.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    SCOPED_TRACE(port_case_name(cases[i]));
    EXPECT_EQ(r.status, runner::RunStatus::Ok) << messages(r.diagnostics);
    EXPECT_FALSE(r.diagnostics.has_errors()) << messages(r.diagnostics);
    EXPECT_NE(r.renderer.find("llvmpipe"), std::string::npos) << r.renderer;
    const bool core = validator::gl_context_for(cases[i].first).core;
    EXPECT_EQ(r.gl_version.find("Core Profile") != std::string::npos, core) << r.gl_version;
  }
}

// What softpipe (GL 3.3) takes: everything but GLSL 4.50. The runner draws in a compatibility
// context, so this is the question `check --port` asks of its second backend.
TEST(PortDriver, SoftpipeTakesAllButGlsl450) {
  auto requests = all_ports();
  for (auto& r : requests)
    r.profile = runner::GlProfile::Compatibility, r.major_version = 3, r.minor_version = 0;
  const auto cases = all_port_cases();
  const auto results = runner::compile_and_link(runner::BackendKind::Softpipe, requests, batch());
  ASSERT_EQ(results.size(), cases.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    SCOPED_TRACE(port_case_name(cases[i]));
    EXPECT_NE(results[i].renderer.find("softpipe"), std::string::npos) << results[i].renderer;
    const auto expected =
        cases[i].first == PortTarget::Glsl450 ? runner::RunStatus::Failed : runner::RunStatus::Ok;
    EXPECT_EQ(results[i].status, expected) << messages(results[i].diagnostics);
  }
}

// The core context is really core: a compatibility-profile shader is refused there, and
// accepted in the compatibility context. (Mesa takes #version 110 and 120 in both.) The refusal
// is the compiler's, whatever Mesa's disk shader cache holds: a warm cache used to turn it into
// a link error ("vertex shader lacks `main'"), a cold one not. The test holds with either.
TEST(PortDriver, CoreContextRefusesCompatibilityGlsl) {
  runner::ProgramCheckRequest r;
  r.vertex_source =
      "#version 150 compatibility\nvoid main() { gl_Position = gl_ModelViewMatrix * gl_Vertex; }\n";
  r.vertex_file = "legacy.vert";
  r.fragment_source = "#version 150 compatibility\nvoid main() { gl_FragColor = gl_Color; }\n";
  r.fragment_file = "legacy.frag";
  r.profile = runner::GlProfile::Core;
  r.major_version = 3;
  r.minor_version = 3;
  auto compat = r;
  compat.profile = runner::GlProfile::Compatibility;
  const auto results = runner::compile_and_link(runner::BackendKind::Llvmpipe, {r, compat});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].status, runner::RunStatus::Failed);
  ASSERT_FALSE(results[0].diagnostics.empty());
  EXPECT_EQ(results[0].diagnostics.items()[0].rule, "backend-compile")
      << messages(results[0].diagnostics);
  EXPECT_NE(messages(results[0].diagnostics).find("compatibility profile is not supported"),
            std::string::npos)
      << messages(results[0].diagnostics);
  EXPECT_EQ(results[1].status, runner::RunStatus::Ok) << messages(results[1].diagnostics);
}

// The driver's compile and link errors arrive as diagnostics, at the line of the text it got.
TEST(PortDriver, CompileAndLinkErrorsAreDiagnostics) {
  runner::ProgramCheckRequest bad;
  bad.vertex_source = "#version 330\nin vec4 p;\nvoid main() {\n  gl_Position = q;\n}\n";
  bad.fragment_source = "#version 330\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  bad.vertex_file = "bad.vert";
  bad.fragment_file = "bad.frag";
  bad.profile = runner::GlProfile::Core;
  bad.major_version = 3;
  bad.minor_version = 3;
  runner::ProgramCheckRequest unlinked = bad;  // a varying whose type differs between the stages
  unlinked.vertex_source =
      "#version 330\nin vec4 p;\nout vec3 v_Normal;\nvoid main() { v_Normal = p.xyz; gl_Position = "
      "p; }\n";
  unlinked.fragment_source =
      "#version 330\nin vec4 v_Normal;\nout vec4 c;\nvoid main() { c = v_Normal; }\n";
  const auto results = runner::compile_and_link(runner::BackendKind::Llvmpipe, {bad, unlinked});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].status, runner::RunStatus::Failed);
  ASSERT_FALSE(results[0].diagnostics.empty());
  EXPECT_EQ(results[0].diagnostics.items()[0].line, 4) << messages(results[0].diagnostics);
  EXPECT_EQ(results[1].status, runner::RunStatus::Failed);
  ASSERT_FALSE(results[1].diagnostics.empty());
  EXPECT_EQ(results[1].diagnostics.items()[0].rule, "backend-link")
      << messages(results[1].diagnostics);
}

// A child that overruns its deadline is killed and reported; the next request gets a new child.
TEST(PortDriver, TimeoutIsReported) {
  runner::IsolationLimits limits;
  limits.timeout_seconds = 0.0;
  runner::ProgramCheckRequest r;
  r.vertex_source = "#version 330\nvoid main() { gl_Position = vec4(0.0); }\n";
  const auto results = runner::compile_and_link(runner::BackendKind::Llvmpipe, {r, r}, limits);
  ASSERT_EQ(results.size(), 2u);
  for (const auto& result : results) {
    EXPECT_EQ(result.status, runner::RunStatus::Timeout);
    ASSERT_FALSE(result.diagnostics.empty());
    EXPECT_EQ(result.diagnostics.items()[0].rule, "backend-timeout");
  }
}

TEST(PortDriver, EglIsRefused) {
  const auto results =
      runner::compile_and_link(runner::BackendKind::Egl, {runner::ProgramCheckRequest{}});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].status, runner::RunStatus::Failed);
  EXPECT_EQ(results[0].diagnostics.items()[0].rule, "backend-context");
}

}  // namespace
}  // namespace shadecheck::test
