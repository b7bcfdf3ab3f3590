// The examples of shaders/examples/, which draw meshes read from OBJ files: each passes on both
// backends as written, and each mistake a user could make in it fails the check.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

void expect_pass_on_both(const std::string& name) {
  const CheckRun run = check_with_json({copy_example(name), "--backend", "all"}, 0);
  for (const char* backend : {"llvmpipe", "softpipe"}) {
    const auto r = result_for(run.json, name, backend);
    if (r.is_null()) continue;
    EXPECT_EQ(r["verdict"], "pass") << backend << ": " << r["reason"];
  }
}

void expect_failure(const std::string& name, const Edit& mistake) {
  const CheckRun run = check_with_json({copy_example(name, {mistake}), "--backend", "softpipe"}, 1);
  const auto r = result_for(run.json, name, "softpipe");
  if (r.is_null()) return;
  EXPECT_TRUE(r["verdict"].get<std::string>().starts_with("fail-"))
      << mistake.from << " -> " << mistake.to << ": " << r["verdict"];
}

TEST(CheckMeshExamples, PointLightedTorusPasses) { expect_pass_on_both("PointLightedTorus"); }
TEST(CheckMeshExamples, LightedFigurePasses) { expect_pass_on_both("LightedFigure"); }

TEST(CheckMeshExamples, PointLightedTorusMistakesFail) {
  for (const Edit& mistake : std::vector<Edit>{
           // The light vector left unnormalised.
           {".frag", "normalize(uLightPosition - vWorldPosition)",
            "(uLightPosition - vWorldPosition)"},
           // The normal in object space: the model matrix rotates the torus.
           {".vert", "vec3(uNormalMatrix * aNormal)", "vec3(aNormal)"},
           // The ambient term forgotten.
           {".frag", " + uAmbient * vColor.rgb", ""},
       })
    expect_failure("PointLightedTorus", mistake);
}

TEST(CheckMeshExamples, LightedFigureMistakesFail) {
  for (const Edit& mistake : std::vector<Edit>{
           // The normal in object space.
           {".vert", "vec3(uNormalMatrix * aNormal)", "aNormal.xyz"},
           // The ambient term twice.
           {".vert", "uAmbient * aColor.rgb", "2.0 * uAmbient * aColor.rgb"},
           // The faces lit from behind: the normal turned around.
           {".vert", "dot(uLightDirection, normal)", "dot(uLightDirection, -normal)"},
       })
    expect_failure("LightedFigure", mistake);
}

}  // namespace
}  // namespace shadecheck::test
