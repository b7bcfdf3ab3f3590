// The check report's images, decoded: the reference image holds the reference's colours, the
// backend image what was drawn, the heatmap the error at each pixel (magenta where coverage
// differs), and the legend the heatmap's scale.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../report/png_decode.h"
#include "program_copy.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

using Pixel = std::array<int, 4>;
constexpr Pixel kBlack{0, 0, 0, 255}, kMagenta{255, 0, 255, 255};

DecodedImage read_png(const std::string& path) {
  const DecodedImage image = decode_png(read_file(path));
  EXPECT_GT(image.width, 0) << path << " does not decode";
  return image;
}

// LightedCube's three visible faces, lit by the directional light (0.5, 3, 4) normalised: each
// face is flat, its red nDotL, as Equation 8.4 gives it for the red cube in white light.
const double kLength = std::sqrt(0.25 + 9.0 + 16.0);
const std::array<double, 3> kFaceRed = {4.0 / kLength, 3.0 / kLength,
                                        0.5 / kLength};  // front, top, right

// Which face a reference pixel shows (0 front, 1 top, 2 right), or -1 for the background or
// an edge pixel of no face's colour.
int face_of(const Pixel& p) {
  for (int f = 0; f < 3; ++f)
    if (std::abs(p[0] - std::lround(kFaceRed[f] * 255.0)) <= 1 && p[1] == 0 && p[2] == 0) return f;
  return -1;
}

struct Report {
  std::string dir;
  nlohmann::json result;
};

Report check_report(const std::string& programs, const std::string& name, int expected_exit,
                    const std::string& backend = "llvmpipe") {
  const std::string dir = make_temp_dir() + "/report";
  const CliRun run = run_cli({"check", programs, "--backend", backend, "--report", dir});
  EXPECT_EQ(run.exit_code, expected_exit) << run.err;
  const auto j = nlohmann::json::parse(read_file(dir + "/results.json"));
  return {dir + "/" + name + "." + backend, result_for(j, name, backend)};
}

TEST(CheckReportImages, TheReferenceImageHoldsTheReferencesColours) {
  const Report r = check_report(copy_program("LightedCube"), "LightedCube", 0);
  const DecodedImage reference = read_png(r.dir + ".reference.png"),
                     backend = read_png(r.dir + ".backend.png");
  ASSERT_EQ(reference.width, 400);
  ASSERT_EQ(reference.height, 400);
  ASSERT_EQ(backend.width, 400);
  for (const auto& [x, row] :
       {std::pair{0, 0}, std::pair{399, 0}, std::pair{0, 399}, std::pair{399, 399}}) {
    EXPECT_EQ(pixel_at(reference, x, row), kBlack) << x << ", " << row;  // the clear colour
    EXPECT_EQ(pixel_at(backend, x, row), kBlack) << x << ", " << row;
  }
  std::array<int, 3> per_face{};
  int lit = 0, off_by_more_than_a_step = 0;
  for (int row = 0; row < 400; ++row)
    for (int x = 0; x < 400; ++x) {
      const Pixel ref = pixel_at(reference, x, row), drawn = pixel_at(backend, x, row);
      for (int c = 0; c < 3; ++c)
        off_by_more_than_a_step += std::abs(ref[c] - drawn[c]) > 1 ? 1 : 0;
      if (ref == kBlack) continue;
      ++lit;
      const int face = face_of(ref);
      ASSERT_GE(face, 0) << "pixel (" << x << ", " << row << ") is (" << ref[0] << ", " << ref[1]
                         << ", " << ref[2] << "), no face's colour";
      ++per_face[static_cast<std::size_t>(face)];
    }
  // Every covered pixel is one of the faces, and the JSON counts them all but the odd pixel at
  // the silhouette where an unlit face (bottom, left, back: nDotL 0) wins and shows black.
  EXPECT_NEAR(lit, r.result["pixels_compared"].get<int>(), 4);
  for (int f = 0; f < 3; ++f)
    EXPECT_GT(per_face[static_cast<std::size_t>(f)], 3000) << "face " << f;
  EXPECT_EQ(off_by_more_than_a_step, 0);  // a pass: what was drawn is the reference within a step
  const DecodedImage legend = read_png(r.dir.substr(0, r.dir.rfind('/')) + "/legend.png");
  ASSERT_GT(legend.width, 2);
  EXPECT_EQ(pixel_at(legend, 0, 0), kBlack);
  EXPECT_EQ(pixel_at(legend, legend.width - 1, 0), (Pixel{255, 255, 255, 255}));
}

// The black-red-yellow-white ramp of report/png.cpp, 0 to 1, in 8-bit steps.
Pixel ramp(double t) {
  const auto to8 = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  return {to8(3 * t), to8(3 * t - 1), to8(3 * t - 2), 255};
}

// Every colour 10% dark: each face's error is a tenth of its colour, and the heatmap, white at
// the worst error (the front face's), shows each face at its share of it. On softpipe, which
// computes the scaled colour in fp32 (llvmpipe's fp16 would move the shares by a few steps).
TEST(CheckReportImages, TheHeatmapShowsEachPixelsErrorOnItsScale) {
  const Report r =
      check_report(copy_program("LightedCube", {scale_frag_colour("LightedCube", 0.9)}),
                   "LightedCube", 1, "softpipe");
  EXPECT_EQ(r.result["verdict"], "fail-tolerance");
  const DecodedImage reference = read_png(r.dir + ".reference.png"),
                     error = read_png(r.dir + ".error.png");
  ASSERT_EQ(error.width, 400);
  ASSERT_EQ(reference.width, 400);
  std::array<int, 3> checked{};
  for (int row = 0; row < 400; ++row)
    for (int x = 0; x < 400; ++x) {
      const int face = face_of(pixel_at(reference, x, row));
      if (pixel_at(reference, x, row) == kBlack) {
        EXPECT_EQ(pixel_at(error, x, row), kBlack);
      }
      if (face < 0) continue;
      const Pixel expected = ramp(kFaceRed[static_cast<std::size_t>(face)] / kFaceRed[0]);
      const Pixel got = pixel_at(error, x, row);
      for (int c = 0; c < 3; ++c)
        ASSERT_LE(std::abs(got[c] - expected[c]), 2)
            << "face " << face << " at (" << x << ", " << row << ")";
      ++checked[static_cast<std::size_t>(face)];
    }
  for (int f = 0; f < 3; ++f) EXPECT_GT(checked[static_cast<std::size_t>(f)], 3000) << "face " << f;
  // The JSON's largest error is the front face's tenth.
  EXPECT_NEAR(r.result["max_abs_error"].get<double>(), 0.1 * kFaceRed[0], 1e-3);
}

// The front and back faces moved out of the view volume: where the reference covers the cube and
// the backend drew nothing, the heatmap is magenta, once per pixel the JSON counts.
TEST(CheckReportImages, ACoverageMismatchIsMagentaInTheHeatmap) {
  const Report r = check_report(
      copy_program("LightedCube",
                   {{".vert", "  v_Color = vec4(diffuse, a_Color.a);",
                     "  v_Color = vec4(diffuse, a_Color.a);\n"
                     "  if (abs(a_Normal.z) > 0.5) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);"}}),
      "LightedCube", 1);
  EXPECT_EQ(r.result["verdict"], "fail-coverage");
  const DecodedImage reference = read_png(r.dir + ".reference.png"),
                     backend = read_png(r.dir + ".backend.png"),
                     error = read_png(r.dir + ".error.png");
  ASSERT_EQ(error.width, 400);
  int magenta = 0, front_face_uncovered = 0;
  for (int row = 0; row < 400; ++row)
    for (int x = 0; x < 400; ++x) {
      if (pixel_at(error, x, row) != kMagenta) continue;
      ++magenta;
      // The backend left it at the clear colour where the reference shows a face.
      EXPECT_EQ(pixel_at(backend, x, row), kBlack);
      front_face_uncovered += face_of(pixel_at(reference, x, row)) == 0 ? 1 : 0;
    }
  EXPECT_EQ(magenta, r.result["coverage_mismatches"].get<int>());
  EXPECT_GT(front_face_uncovered, 1000);
}

}  // namespace
}  // namespace shadecheck::test
