// How tight the derived bounds are, as a tested property: each chapter program's largest and mean
// bound stay under a cap (twice what the check gave when the caps were set; docs/check.md), and
// a colour 0.4% dark fails wherever that is more than the bound allows.
#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

// The largest and the mean bound over red, green and blue, as measured on both backends (they
// agree to four digits), and whether a colour scaled by 0.996 is beyond the bound: the
// per-fragment programs light in mediump, whose minimum precision (2^-10 relative per
// operation) leaves a bound near 1% of the colour, more than the 0.4% change.
struct Measured {
  double max_bound;
  double mean_bound;
  bool scaled_colour_fails;
};

const std::map<std::string, Measured> kMeasured = {
    {"LightedCube", {5.56e-4, 4.57e-4, true}},
    {"LightedCube_ambient", {6.67e-4, 5.68e-4, true}},
    {"LightedCube_animation", {5.05e-4, 4.89e-4, true}},
    {"LightedTranslatedRotatedCube", {7.41e-4, 4.40e-4, true}},
    {"PointLightedCube", {7.55e-4, 5.22e-4, true}},
    {"PointLightedCube_animation", {8.27e-4, 5.09e-4, true}},
    {"PointLightedCube_perFragment", {1.60e-2, 8.55e-3, false}},
    {"PointLightedSphere", {1.76e-3, 5.41e-4, true}},
    {"PointLightedSphere_perFragment", {1.53e-2, 1.04e-2, false}},
};

// A bound may grow to twice what was measured before this test fails.
constexpr double kCapFactor = 2.0;

double largest_rgb(const nlohmann::json& rgba) {
  return std::max({rgba[0].get<double>(), rgba[1].get<double>(), rgba[2].get<double>()});
}

TEST(CheckTightness, TheTableCoversEveryChapterProgram) {
  std::vector<std::string> listed;
  for (const auto& [name, m] : kMeasured) listed.push_back(name);
  EXPECT_EQ(listed, chapter_programs());
}

TEST(CheckTightness, EveryChapterProgramsBoundsStayUnderTheirCaps) {
  const CheckRun run = check_with_json({"shaders", "--backend", "all"}, 0);
  for (const std::string& name : chapter_programs())
    for (const char* backend : {"llvmpipe", "softpipe"}) {
      const auto r = result_for(run.json, name, backend);
      if (r.is_null()) continue;
      const Measured& m = kMeasured.at(name);
      const double max_bound = largest_rgb(r["max_bound_rgba"]),
                   mean_bound = largest_rgb(r["mean_bound_rgba"]);
      EXPECT_LT(max_bound, kCapFactor * m.max_bound) << name << " on " << backend;
      EXPECT_LT(mean_bound, kCapFactor * m.mean_bound) << name << " on " << backend;
      // The mean is over the compared pixels, so it is at most the largest, and it is not zero.
      EXPECT_GT(mean_bound, 0.0) << name;
      EXPECT_LE(mean_bound, max_bound) << name;
      // The backend's error is within the bound, and the bound is not vacuous against it.
      EXPECT_LT(r["max_abs_error"].get<double>(), max_bound) << name;
    }
}

TEST(CheckTightness, AColourScaledBy0996FailsWhereItExceedsTheBound) {
  const std::string dir = make_temp_dir();
  for (const std::string& name : chapter_programs())
    copy_program(name, {scale_frag_colour(name, 0.996)}, dir);
  const CheckRun run = check_with_json({dir, "--backend", "all"}, 1);
  for (const std::string& name : chapter_programs())
    for (const char* backend : {"llvmpipe", "softpipe"}) {
      const auto r = result_for(run.json, name, backend);
      if (r.is_null()) continue;
      const bool fails = kMeasured.at(name).scaled_colour_fails;
      EXPECT_EQ(r["verdict"], fails ? "fail-tolerance" : "pass")
          << name << " on " << backend << ": " << r["reason"];
      EXPECT_EQ(r["coverage_mismatches"], 0) << name;
      // The change is 0.4% of the colour: its largest error is about 0.4% of the brightest red.
      EXPECT_GT(r["max_abs_error"].get<double>(), 2e-3) << name << " on " << backend;
      if (fails) {
        EXPECT_GT(r["pixels_out_of_tolerance"].get<int>(), 1000) << name << " on " << backend;
      }
    }
}

}  // namespace
}  // namespace shadecheck::test
