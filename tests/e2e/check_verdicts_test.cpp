// Every verdict of the check, end to end through the CLI: a chapter program broken in one way,
// in a folder of its own, and the verdict it must get in the JSON and on the text line.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

// Checks `dir` on `backend` alone and expects `program` to get `verdict` in both outputs.
nlohmann::json expect_verdict(const std::string& dir, const std::string& program,
                              const std::string& backend, const std::string& verdict) {
  const CheckRun run = check_with_json({dir, "--backend", backend}, verdict == "pass" ? 0 : 1);
  const nlohmann::json r = result_for(run.json, program, backend);
  if (r.is_null()) return r;
  EXPECT_EQ(r["verdict"], verdict) << r["reason"];
  EXPECT_TRUE(text_has_verdict(run.out + run.err, program, backend, verdict)) << run.out << run.err;
  return r;
}

TEST(CheckVerdicts, TheChapterProgramPasses) {
  const auto r = expect_verdict(copy_program("LightedCube"), "LightedCube", "softpipe", "pass");
  EXPECT_EQ(r["reason"], "");
}

TEST(CheckVerdicts, AColourOnePercentDarkIsFailTolerance) {
  const auto r =
      expect_verdict(copy_program("LightedCube", {scale_frag_colour("LightedCube", 0.99)}),
                     "LightedCube", "softpipe", "fail-tolerance");
  EXPECT_GT(r["pixels_out_of_tolerance"].get<int>(), 1000);
  EXPECT_EQ(r["coverage_mismatches"], 0);
  EXPECT_NE(r["reason"].get<std::string>().find("darker"), std::string::npos) << r["reason"];
}

// A colour 0.1% dark fails everywhere; the depth-order ties on the cube's edges must not make
// the other face's colour the run's worst: its figures stay those of the mistake.
TEST(CheckVerdicts, DepthTiesDoNotInflateTheWorstError) {
  const std::string name = "LightedCube_animation";
  const auto r = expect_verdict(copy_program(name, {scale_frag_colour(name, 0.999)}), name,
                                "softpipe", "fail-tolerance");
  EXPECT_LT(r["max_abs_error"].get<double>(), 2e-3) << r["reason"];
  EXPECT_GT(r["max_abs_error"].get<double>(), 1e-4) << r["reason"];
}

// A vertex output beyond its bound where the image is still right: the fragment shader
// normalises v_Normal, so doubling it changes no pixel, but the captured output is wrong.
TEST(CheckVerdicts, AWrongVertexOutputUnderARightImageIsFailVertex) {
  const std::string name = "PointLightedCube_perFragment";
  const auto r = expect_verdict(
      copy_program(name, {{".vert", "v_Normal = normalize(", "v_Normal = 2.0 * normalize("}}), name,
      "softpipe", "fail-vertex");
  EXPECT_EQ(r["pixels_out_of_tolerance"], 0);
  EXPECT_EQ(r["coverage_mismatches"], 0);
  EXPECT_GT(r["vertex_outputs"]["beyond_bound"].get<int>(), 0);
  EXPECT_NE(r["reason"].get<std::string>().find("vertices leave the vertex stage"),
            std::string::npos)
      << r["reason"];
}

// The world position a per-fragment program hands on, its model matrix multiplied transposed
// (a rotation by -90 degrees where the scene has +90): the MVP is right, so coverage holds.
TEST(CheckVerdicts, AWorldPositionThroughTheTransposedModelMatrixFails) {
  const std::string name = "PointLightedCube_perFragment";
  const CheckRun run =
      check_with_json({copy_program(name, {{".vert", "vec3(u_ModelMatrix * a_Position)",
                                            "vec3(a_Position * u_ModelMatrix)"}}),
                       "--backend", "softpipe"},
                      1);
  const auto r = result_for(run.json, name, "softpipe");
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["coverage_mismatches"], 0);
  EXPECT_GT(r["vertex_outputs"]["beyond_bound"].get<int>(), 0);
  EXPECT_NE(r["verdict"], "pass");
}

// Mistakes outside the diagnosis's list fail without a false "matches the model with" hint: a
// wrong constant (the clamp at 0.2), a channel swapped, a squared cosine. A point light
// computed from the wrong side gets no directional model's hint either.
TEST(CheckVerdicts, MistakesOutsideTheDiagnosisGetNoHint) {
  struct Case {
    const char* program;
    Edit edit;
  };
  const Case cases[] = {
      {"LightedCube",
       {".vert", "max(dot(u_LightDirection, normal), 0.0)",
        "max(dot(u_LightDirection, normal), 0.2)"}},
      {"LightedCube",
       {".vert", "v_Color = vec4(diffuse, a_Color.a)", "v_Color = vec4(diffuse.brg, a_Color.a)"}},
      {"LightedCube", {".vert", "vec3(a_Color) * nDotL", "vec3(a_Color) * nDotL * nDotL"}},
      {"PointLightedCube",
       {".vert", "normalize(u_LightPosition - vec3(vertexPosition))",
        "normalize(vec3(vertexPosition) - u_LightPosition)"}},
  };
  for (const Case& c : cases) {
    const auto r =
        expect_verdict(copy_program(c.program, {c.edit}), c.program, "softpipe", "fail-tolerance");
    EXPECT_EQ(r["reason"].get<std::string>().find("matches the model"), std::string::npos)
        << c.edit.to << ": " << r["reason"];
  }
}

// An MVP scaled by two draws the same image (the divide by w undoes it), and a gl_Position with
// its depth halved keeps the cube's faces in order: the image is right, the positions are not.
TEST(CheckVerdicts, AnMvpScaledByTwoIsFailVertex) {
  const auto r = expect_verdict(copy_program("LightedCube", {{".vert", "u_MvpMatrix * a_Position",
                                                              "(2.0 * u_MvpMatrix) * a_Position"}}),
                                "LightedCube", "llvmpipe", "fail-vertex");
  EXPECT_EQ(r["coverage_mismatches"], 0);
  EXPECT_EQ(r["pixels_out_of_tolerance"], 0);
  EXPECT_EQ(r["vertex_positions"]["beyond_bound"], 24);
  EXPECT_NE(r["reason"].get<std::string>().find("gl_Position beyond its bound"), std::string::npos)
      << r["reason"];
}

TEST(CheckVerdicts, AGlPositionWithItsDepthHalvedIsFailVertex) {
  const std::string name = "PointLightedCube";
  const auto r = expect_verdict(
      copy_program(name, {{".vert", "gl_Position = u_MvpMatrix * a_Position;",
                           "gl_Position = u_MvpMatrix * a_Position; gl_Position.z *= 0.5;"}}),
      name, "softpipe", "fail-vertex");
  EXPECT_EQ(r["coverage_mismatches"], 0);
  EXPECT_GT(r["vertex_positions"]["beyond_bound"].get<int>(), 0);
}

TEST(CheckVerdicts, ATransposedMvpIsFailCoverage) {
  const auto r = expect_verdict(copy_program("LightedCube", {{".vert", "u_MvpMatrix * a_Position",
                                                              "a_Position * u_MvpMatrix"}}),
                                "LightedCube", "softpipe", "fail-coverage");
  EXPECT_GT(r["coverage_mismatches"].get<int>(), 1000);
}

TEST(CheckVerdicts, ScaledGeometryIsFailCoverage) {
  const auto r = expect_verdict(
      copy_program("LightedCube", {{".vert", "u_MvpMatrix * a_Position",
                                    "u_MvpMatrix * vec4(a_Position.xyz * 1.05, 1.0)"}}),
      "LightedCube", "llvmpipe", "fail-coverage");
  EXPECT_GT(r["coverage_mismatches"].get<int>(), 500);
  EXPECT_NE(r["reason"].get<std::string>().find("not the scene's"), std::string::npos)
      << r["reason"];
}

// The front and back faces' vertices (normal +-z) collapsed to a point outside the view volume:
// both faces are gone, and where the front one was the backend draws nothing. (Dropping the
// front face alone shows the unlit inside of the cube there: covered, so fail-tolerance.)
TEST(CheckVerdicts, DroppedFacesAreFailCoverage) {
  const auto r = expect_verdict(
      copy_program("LightedCube",
                   {{".vert", "  v_Color = vec4(diffuse, a_Color.a);",
                     "  v_Color = vec4(diffuse, a_Color.a);\n"
                     "  if (abs(a_Normal.z) > 0.5) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);"}}),
      "LightedCube", "llvmpipe", "fail-coverage");
  EXPECT_GT(r["coverage_mismatches"].get<int>(), 5000);
}

// A point light 50000 units away: the fragment shader's light vector is beyond mediump's
// guaranteed range (2^14), so the bound is infinite there, and the run is neither a pass nor a
// tolerance failure, whatever softpipe's fp32 computes.
TEST(CheckVerdicts, ALightBeyondMediumpsRangeIsUnbounded) {
  const std::string name = "PointLightedCube_perFragment";
  const auto r = expect_verdict(copy_program(name, {{".scene.toml", "position = [0.0, 3.0, 4.0]",
                                                     "position = [0.0, 30000.0, 40000.0]"}}),
                                name, "softpipe", "unbounded");
  EXPECT_GT(r["pixels_unbounded"].get<int>(), 10000);
  EXPECT_EQ(r["pixels_out_of_tolerance"], 0);
}

TEST(CheckVerdicts, ADrawPastItsLimitIsTimeout) {
  const CheckRun run = check_with_json(
      {"tests/check_cases/looping", "--backend", "softpipe", "--timeout", "0.5"}, 1);
  const auto r = result_for(run.json, "looping", "softpipe");
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["verdict"], "timeout");
  EXPECT_TRUE(text_has_verdict(run.out + run.err, "looping", "softpipe", "timeout")) << run.err;
}

// The children's fault hook (runner/isolated_run.h) makes the first draw's child abort, or
// allocate until its address-space limit refuses: what a driver's failed assertion and a shader
// that exhausts memory look like to the parent.
void expect_fault_verdict(const char* fault, const std::string& verdict) {
  const std::string dir = copy_program("LightedCube");
  ::setenv("SHADECHECK_TEST_CHILD_FAULT", fault, 1);
  const CheckRun run = check_with_json({dir, "--backend", "llvmpipe"}, 1);
  ::unsetenv("SHADECHECK_TEST_CHILD_FAULT");
  const auto r = result_for(run.json, "LightedCube", "llvmpipe");
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["verdict"], verdict) << r.dump(1);
  EXPECT_TRUE(text_has_verdict(run.out + run.err, "LightedCube", "llvmpipe", verdict)) << run.err;
}

TEST(CheckVerdicts, AChildThatAbortsIsCrashed) { expect_fault_verdict("abort:0", "crashed"); }

TEST(CheckVerdicts, AChildOutOfMemoryIsOutOfMemory) {
  expect_fault_verdict("oom:0", "out-of-memory");
}

// A program whose varyings have names of its own: compared once the scene binds them to the
// vertex outputs they hold, so that a wrong one fails as under the chapter's names; unbound,
// nothing is compared. A varying bound to a uniform's semantic is refused.
std::vector<Edit> renamed_varyings(const std::string& normal_assignment) {
  std::vector<Edit> edits;
  for (const char* file : {".vert", ".frag"})
    for (int i = 0; i < 2; ++i) {
      edits.push_back({file, "v_Normal", "vNormal"});
      edits.push_back({file, "v_Position", "vWorldPos"});
    }
  edits.push_back({".vert", "vNormal = normalize(", normal_assignment});
  return edits;
}

TEST(CheckVerdicts, VaryingsOfOtherNamesAreComparedWhereTheSceneBindsThem) {
  const std::string name = "PointLightedSphere_perFragment";
  const Edit bindings{".scene.toml", "[lighting]",
                      "[bindings]\nvNormal = \"world_normal\"\nvWorldPos = \"world_position\"\n\n"
                      "[lighting]"};
  std::vector<Edit> right = renamed_varyings("vNormal = normalize(");
  right.push_back(bindings);
  const CheckRun bound = check_with_json({copy_program(name, right), "--backend", "softpipe"}, 0);
  const auto r = result_for(bound.json, name, "softpipe");
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["verdict"], "pass") << r["reason"];
  EXPECT_EQ(r["vertex_outputs"]["count"], 2 * 196);

  std::vector<Edit> wrong = renamed_varyings("vNormal = 2.0 * normalize(");
  wrong.push_back(bindings);
  const auto w = expect_verdict(copy_program(name, wrong), name, "softpipe", "fail-vertex");
  EXPECT_GT(w["vertex_outputs"]["beyond_bound"].get<int>(), 0);

  const CheckRun unbound = check_with_json(
      {copy_program(name, renamed_varyings("vNormal = 2.0 * normalize(")), "--backend", "softpipe"},
      0);
  const auto u = result_for(unbound.json, name, "softpipe");
  ASSERT_FALSE(u.is_null());
  EXPECT_EQ(u["vertex_outputs"]["count"], 0);

  std::vector<Edit> misbound = renamed_varyings("vNormal = normalize(");
  misbound.push_back(
      {".scene.toml", "[lighting]", "[bindings]\nvNormal = \"light_color\"\n\n[lighting]"});
  const CheckRun refused =
      check_with_json({copy_program(name, misbound), "--backend", "softpipe"}, 2);
  EXPECT_NE(refused.err.find("varying 'vNormal' is bound to 'light_color', which is not a vertex "
                             "output"),
            std::string::npos)
      << refused.err;
}

}  // namespace
}  // namespace shadecheck::test
