// `shadecheck extremes` end to end: the whole catalogue once on both backends (real OSMesa, the
// real reference), then its JSON and report checked. CTest runs every test in a process of its
// own, so the expectations on the one run are one test, a section each; they are the cases whose
// outcome the specification settles (docs/extremes.md gives the measured numbers).
#include <cstdlib>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Study {
  CliRun run;
  json j;
  std::string report;
};

const Study& study() {
  static const Study s = [] {
    Study out;
    const std::string dir = make_temp_dir();
    out.report = dir + "/report";
    out.run = run_cli({"extremes", "--json", dir + "/extremes.json", "--report", out.report});
    out.j = json::parse(read_file(dir + "/extremes.json"), nullptr, false);
    return out;
  }();
  return s;
}

const json& find_case(const std::string& name) {
  static const json none;
  for (const auto& c : study().j["cases"]) {
    if (c["name"] == name) return c;
  }
  ADD_FAILURE() << "no case " << name;
  return none;
}

double number(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::infinity();
}

void every_case_gets_one_of_the_four_verdicts() {
  const auto& s = study();
  EXPECT_EQ(s.run.exit_code, 0) << s.run.err;
  ASSERT_TRUE(s.j.is_object()) << s.run.err;
  const auto& cases = s.j["cases"];
  ASSERT_GE(cases.size(), 20u);
  const std::set<std::string> verdicts{"conforms", "undefined", "finding", "reference-unstable"};
  std::set<std::string> names;
  for (const auto& c : cases) {
    EXPECT_TRUE(c["name"].is_string());
    EXPECT_TRUE(names.insert(c["name"].get<std::string>()).second) << c["name"];
    EXPECT_TRUE(verdicts.count(c["verdict"].get<std::string>()))
        << c["name"] << ": " << c["verdict"];
    EXPECT_FALSE(c["reason"].get<std::string>().empty()) << c["name"];
    ASSERT_EQ(c["backends"].size(), 2u) << c["name"];
    for (const auto& b : c["backends"]) {
      EXPECT_TRUE(b["ran"].get<bool>()) << c["name"] << " on " << b["backend"];
      for (const char* field : {"backend", "verdict", "pixels_compared", "coverage_mismatches",
                                "beyond_bound", "undefined_pixels", "nan_pixels", "inf_pixels",
                                "max_abs_error", "vs_stable_reference"}) {
        EXPECT_TRUE(b.contains(field)) << c["name"] << ": " << field;
      }
    }
    for (const char* field :
         {"unstable_pixels", "fp32_drift", "fp16_drift", "max_form_difference"}) {
      EXPECT_TRUE(c["reference"].contains(field)) << c["name"] << ": " << field;
    }
    if (!c["robust"].is_null()) {
      EXPECT_TRUE(verdicts.count(c["robust"]["verdict"].get<std::string>())) << c["name"];
      EXPECT_EQ(c["robust"]["backends"].size(), 2u) << c["name"];
      EXPECT_FALSE(c["robust"]["summary"].get<std::string>().empty()) << c["name"];
    }
  }
  int total = 0;
  for (const char* v : {"conforms", "undefined", "finding", "reference-unstable"})
    total += s.j["summary"][v].get<int>();
  EXPECT_EQ(total, static_cast<int>(cases.size()));
  std::set<std::string> backends;
  for (const auto& r : s.j["runs_on"]) backends.insert(r["backend"].get<std::string>());
  EXPECT_EQ(backends, (std::set<std::string>{"llvmpipe", "softpipe"}));
  // How long it takes is bench/'s to measure, not a test's (docs/extremes.md gives the figure).
  EXPECT_GT(s.j["summary"]["wall_seconds"].get<double>(), 0.0);
}

void a_zero_length_normal_is_undefined_and_the_guarded_normalize_conforms() {
  const auto& c = find_case("normal_zero");
  EXPECT_EQ(c["verdict"], "undefined");
  EXPECT_NE(c["rule"].get<std::string>().find("section 8.2"), std::string::npos);
  for (const auto& b : c["backends"])
    EXPECT_GT(b["undefined_pixels"]["no_value"].get<int>(), 5000) << b["backend"];
  EXPECT_EQ(c["robust"]["verdict"], "conforms");
}

void a_mirror_matrix_conforms() {
  const auto& c = find_case("model_mirror");
  EXPECT_EQ(c["verdict"], "conforms") << c["reason"];
  for (const auto& b : c["backends"]) EXPECT_LT(number(b["max_abs_error"]), 1e-5);
}

void translation_1e7_loses_the_colour_and_camera_relative_positions_give_it_back() {
  const auto& c = find_case("translate_1e7");
  EXPECT_TRUE(c["verdict"] == "undefined" || c["verdict"] == "finding") << c["verdict"];
  EXPECT_EQ(c["robust"]["host"], "camera-relative");
  EXPECT_EQ(c["robust"]["verdict"], "conforms");
  for (std::size_t i = 0; i < 2; ++i) {
    const double before = number(c["backends"][i]["vs_stable_reference"]["max_abs_error"]);
    const double after = number(c["robust"]["backends"][i]["vs_stable_reference"]["max_abs_error"]);
    EXPECT_GT(before, 0.02) << c["backends"][i]["backend"];  // several 8-bit steps
    EXPECT_LT(after, before / 1000) << c["backends"][i]["backend"];
    // Visibly: thousands of pixels more than half an 8-bit step off, and none once robust.
    EXPECT_GT(c["backends"][i]["vs_stable_reference"]["visibly_different"].get<int>(), 1000);
    EXPECT_EQ(c["robust"]["backends"][i]["vs_stable_reference"]["visibly_different"], 0);
  }
  // The double reference itself is stable there: world and camera-relative agree.
  EXPECT_EQ(c["reference"]["unstable_pixels"], 0);
  EXPECT_LT(number(c["reference"]["max_frame_difference"]), 1e-6);
}

void a_singular_model_matrix_has_no_inverse_transpose_but_a_cofactor_form() {
  const auto& c = find_case("model_singular");
  EXPECT_EQ(c["verdict"], "reference-unstable") << c["reason"];
  EXPECT_GT(c["reference"]["exact_nonfinite_pixels"].get<int>(), 0);
  EXPECT_EQ(c["reference"]["stable_nonfinite_pixels"], 0);
  // The robust variant: the cofactor form and back faces culled, so no depth tie is left.
  EXPECT_EQ(c["robust"]["verdict"], "conforms") << c["robust"]["summary"];
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(number(c["backends"][i]["vs_stable_reference"]["max_abs_error"]), 0.5);
    EXPECT_LT(number(c["robust"]["backends"][i]["vs_stable_reference"]["max_abs_error"]), 1e-5);
  }
}

// Culling is the robust change for the cube flattened to 1e-7: its faces no longer tie in depth.
void culling_the_flattened_cube_leaves_no_depth_tie() {
  const auto& c = find_case("model_scale_1e-7");
  EXPECT_EQ(c["verdict"], "undefined") << c["reason"];
  EXPECT_EQ(c["robust"]["host"], "cull-back-faces");
  EXPECT_EQ(c["robust"]["verdict"], "conforms") << c["robust"]["summary"];
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(c["backends"][i]["undefined_pixels"]["depth_tie"].get<int>(), 10);
    EXPECT_EQ(c["robust"]["backends"][i]["undefined_pixels"]["depth_tie"], 0);
    EXPECT_LT(number(c["robust"]["backends"][i]["vs_stable_reference"]["max_abs_error"]), 1e-5);
  }
}

void nan_and_infinity_in_the_output_are_counted_and_shown() {
  for (const auto& b : find_case("uniform_nan")["backends"])
    EXPECT_GT(b["nan_pixels"].get<int>(), 1000) << b["backend"];
  for (const auto& b : find_case("uniform_inf_ambient")["backends"])
    EXPECT_GT(b["inf_pixels"].get<int>(), 1000) << b["backend"];
  EXPECT_EQ(find_case("uniform_nan")["verdict"], "undefined");
  const auto& report = study().report;
  EXPECT_TRUE(fs::exists(report + "/uniform_nan.llvmpipe.backend.png"));
  EXPECT_TRUE(fs::exists(report + "/uniform_nan.softpipe.error.png"));
  EXPECT_TRUE(fs::exists(report + "/uniform_nan_robust.llvmpipe.backend.png"));
  // The NaN and infinity maps: only where the output has them.
  EXPECT_TRUE(fs::exists(report + "/uniform_nan.llvmpipe.nonfinite.png"));
  EXPECT_TRUE(fs::exists(report + "/uniform_inf_ambient.softpipe.nonfinite.png"));
  EXPECT_FALSE(fs::exists(report + "/model_mirror.llvmpipe.nonfinite.png"));
  EXPECT_NE(read_file(report + "/index.md").find("## uniform_nan"), std::string::npos);
}

void the_robust_normalize_keeps_huge_normals() {
  const auto& c = find_case("normal_huge");
  EXPECT_EQ(c["verdict"], "undefined");
  EXPECT_EQ(c["robust"]["verdict"], "conforms");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(number(c["backends"][i]["vs_stable_reference"]["max_abs_error"]), 0.5);
    EXPECT_LT(number(c["robust"]["backends"][i]["vs_stable_reference"]["max_abs_error"]), 1e-5);
  }
}

// Every pixel whose coverage differs from the reference's is explained by the depth limits. The
// reference clips at the viewport as the draw module does, so model_nonuniform, whose silhouette
// runs off the canvas, matches the backends' coverage pixel for pixel.
void every_coverage_difference_is_explained() {
  for (const auto& c : study().j["cases"]) {
    for (const auto& b : c["backends"])
      EXPECT_EQ(b["coverage_mismatches"], 0) << c["name"] << " on " << b["backend"];
  }
  const auto& c = find_case("model_nonuniform");
  EXPECT_EQ(c["verdict"], "conforms") << c["reason"];
  for (const auto& b : c["backends"]) EXPECT_EQ(b["check_verdict"], "pass") << b["backend"];
}

TEST(Extremes, TheWholeCatalogue) {
  {
    SCOPED_TRACE("every_case_gets_one_of_the_four_verdicts");
    every_case_gets_one_of_the_four_verdicts();
  }
  {
    SCOPED_TRACE("a_zero_length_normal_is_undefined_and_the_guarded_normalize_conforms");
    a_zero_length_normal_is_undefined_and_the_guarded_normalize_conforms();
  }
  {
    SCOPED_TRACE("a_mirror_matrix_conforms");
    a_mirror_matrix_conforms();
  }
  {
    SCOPED_TRACE("translation_1e7_loses_the_colour_and_camera_relative_positions_give_it_back");
    translation_1e7_loses_the_colour_and_camera_relative_positions_give_it_back();
  }
  {
    SCOPED_TRACE("a_singular_model_matrix_has_no_inverse_transpose_but_a_cofactor_form");
    a_singular_model_matrix_has_no_inverse_transpose_but_a_cofactor_form();
  }
  {
    SCOPED_TRACE("culling_the_flattened_cube_leaves_no_depth_tie");
    culling_the_flattened_cube_leaves_no_depth_tie();
  }
  {
    SCOPED_TRACE("nan_and_infinity_in_the_output_are_counted_and_shown");
    nan_and_infinity_in_the_output_are_counted_and_shown();
  }
  {
    SCOPED_TRACE("the_robust_normalize_keeps_huge_normals");
    the_robust_normalize_keeps_huge_normals();
  }
  {
    SCOPED_TRACE("every_coverage_difference_is_explained");
    every_coverage_difference_is_explained();
  }
}

TEST(Extremes, ACaseThatFailsToRunSaysWhyAndTheOthersGoOn) {
  const std::string dir = make_temp_dir();
  const std::string shaders = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/extremes/";
  write_file(dir + "/catalogue.toml",
             "[[case]]\nname = \"crashes\"\ncovers = \"a driver crash\"\nscene = \"" + shaders +
                 "normal_zero.scene.toml\"\n\n"
                 "[[case]]\nname = \"runs\"\ncovers = \"the next case\"\nscene = \"" +
                 shaders + "model_mirror.scene.toml\"\n");
  ::setenv("SHADECHECK_TEST_CHILD_FAULT", "segv:0",
           1);  // the children's fault hook (runner/isolated_run.h)
  const CliRun run = run_cli({"extremes", dir, "--json", dir + "/out.json"});
  ::unsetenv("SHADECHECK_TEST_CHILD_FAULT");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const json j = json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["cases"].size(), 2u);
  EXPECT_EQ(j["cases"][0]["verdict"], "finding");
  EXPECT_NE(j["cases"][0]["reason"].get<std::string>().find("crashed"), std::string::npos)
      << j["cases"][0]["reason"];
  EXPECT_EQ(j["cases"][1]["verdict"], "conforms") << j["cases"][1]["reason"];
}

TEST(Extremes, ACaseThatHangsTimesOutAndTheOthersGoOn) {
  const std::string dir = make_temp_dir();
  const std::string root = std::string(SHADECHECK_SOURCE_DIR);
  // tests/check_cases/looping: a fragment shader that keeps llvmpipe busy for seconds.
  write_file(dir + "/catalogue.toml",
             "[[case]]\nname = \"hangs\"\ncovers = \"a shader that does not finish\"\nscene = \"" +
                 root +
                 "/tests/check_cases/looping/looping.scene.toml\"\n\n"
                 "[[case]]\nname = \"runs\"\ncovers = \"the next case\"\nscene = \"" +
                 root + "/shaders/extremes/model_mirror.scene.toml\"\n");
  const CliRun run = run_cli(
      {"extremes", dir, "--backend", "llvmpipe", "--timeout", "1", "--json", dir + "/out.json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const json j = json::parse(read_file(dir + "/out.json"));
  ASSERT_EQ(j["cases"].size(), 2u);
  EXPECT_EQ(j["cases"][0]["verdict"], "finding");
  EXPECT_FALSE(j["cases"][0]["backends"][0]["ran"].get<bool>());
  EXPECT_NE(j["cases"][0]["reason"].get<std::string>().find("time"), std::string::npos)
      << j["cases"][0]["reason"];
  EXPECT_EQ(j["cases"][1]["verdict"], "conforms") << j["cases"][1]["reason"];
}

TEST(Extremes, AMissingCatalogueIsBadInput) {
  const CliRun run = run_cli({"extremes", make_temp_dir()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("extremes-catalogue"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
