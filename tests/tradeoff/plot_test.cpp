// The trade-off plot read back from its PNG: the axes, their decade labels and each point's
// marker where the plot's log scales put it. The layout (a 960x620 image, margins 96 left, 300
// right, 40 top, 70 bottom, black axes two pixels wide), the series colours and the one-step
// line's are tradeoff/plot.cpp's; the checks are shown to fail on a blank image and on a plot of
// other data.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "../report/png_decode.h"
#include "report/png.h"
#include "tradeoff/plot.h"

namespace shadecheck::tradeoff {
namespace {

using test::decode_png;
using test::DecodedImage;
using test::pixel_at;

constexpr int kWidth = 960, kHeight = 620;
constexpr int kX0 = 96, kX1 = kWidth - 300, kY0 = kHeight - 70, kY1 = 40;  // the plot area
constexpr std::array<int, 3> kPerVertex{31, 119, 180}, kMediump{255, 127, 14}, kHighp{44, 160, 44};
constexpr std::array<int, 3> kStep{200, 40, 40};

struct Sample {
  double ms, error;
  scene::Evaluation evaluation;
  const char* precision;
  SweepBackend backend;
  ProgramForm form;
};

// One point on the front (the fastest is also the most accurate), so that no front line
// crosses the other markers; none near the one-step line at 1/255.
const std::vector<Sample> kSamples = {
    {0.5, 0.002, scene::Evaluation::PerFragment, "highp", SweepBackend::Llvmpipe,
     ProgramForm::Source},
    {3.0, 0.02, scene::Evaluation::PerVertex, "mediump", SweepBackend::Softpipe,
     ProgramForm::Source},
    {30.0, 0.2, scene::Evaluation::PerFragment, "mediump", SweepBackend::LlvmpipeFp32,
     ProgramForm::Source},
    {200.0, 0.05, scene::Evaluation::PerFragment, "mediump", SweepBackend::Softpipe,
     ProgramForm::PortedO},
};

std::vector<Point> points_of(const std::vector<Sample>& samples) {
  std::vector<Point> points;
  for (const Sample& s : samples) {
    Point p;
    p.config.study = "PointLightedSphere";
    p.config.evaluation = s.evaluation;
    p.config.precision = s.precision;
    p.config.backend = s.backend;
    p.config.form = s.form;
    p.measured = true;
    p.timing.median_ms = s.ms;
    p.error.max_abs = s.error;
    points.push_back(p);
  }
  return points;
}

DecodedImage render(const std::vector<Sample>& samples) {
  const auto points = points_of(samples);
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return decode_png(encode_png(tradeoff_plot(points, all, ErrorMetric::Max)));
}

DecodedImage blank() {
  Rgba8Image white;
  white.width = kWidth, white.height = kHeight;
  white.pixels.assign(static_cast<std::size_t>(kWidth) * kHeight * 4, 255);
  return decode_png(encode_png(white));
}

// The plot's scale: whole decades holding [lo, hi], from pixel `from` to pixel `to`.
struct Decades {
  double lo, hi;
  int from, to;
  int at(double v) const {
    return from + static_cast<int>(std::lround((std::log10(v) - lo) / (hi - lo) * (to - from)));
  }
};

// The time axis holds 0.5 to 200 ms; the error axis 0.002 to 0.2 and the one-step line.
const Decades kTime{-1, 3, kX0, kX1};
const Decades kError{-3, 0, kY0, kY1};

bool dark(const DecodedImage& image, int x, int y) {
  const auto p = pixel_at(image, x, y);
  return p[0] < 64 && p[1] < 64 && p[2] < 64;
}

bool is(const DecodedImage& image, int x, int y, const std::array<int, 3>& c) {
  const auto p = pixel_at(image, x, y);
  return p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
}

::testing::AssertionResult dark_row(const DecodedImage& image, int row, int from, int to) {
  for (int x = from; x <= to; ++x)
    if (!dark(image, x, row))
      return ::testing::AssertionFailure() << "row " << row << " is not dark at x " << x;
  return ::testing::AssertionSuccess();
}

// The one-step line, two pixels wide and drawn after the axes, crosses the y axis in its colour.
::testing::AssertionResult dark_column(const DecodedImage& image, int column, int from, int to) {
  const int step_row = kError.at(1.0 / 255.0);
  for (int y = from; y <= to; ++y) {
    const bool crossing = y == step_row - 1 || y == step_row;
    if (crossing ? !is(image, column, y, kStep) : !dark(image, column, y))
      return ::testing::AssertionFailure()
             << "column " << column << " is not " << (crossing ? "the step line's colour" : "dark")
             << " at y " << y;
  }
  return ::testing::AssertionSuccess();
}

// At least a glyph's worth of dark pixels in the box where the plot writes `label`.
::testing::AssertionResult label_at(const DecodedImage& image, const std::string& label, int left,
                                    int top) {
  const int right = left + plot::text_width(label), bottom = top + plot::kLabelHeight;
  int count = 0;
  for (int y = top - 1; y <= bottom + 1; ++y)
    for (int x = left - 1; x <= right + 1; ++x) count += dark(image, x, y) ? 1 : 0;
  if (count >= 10 * static_cast<int>(label.size())) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "label '" << label << "' at (" << left << ", " << top
                                       << "): only " << count << " dark pixels";
}

::testing::AssertionResult x_label(const DecodedImage& image, const std::string& label,
                                   double value) {
  return label_at(image, label, kTime.at(value) - plot::text_width(label) / 2, kY0 + 10);
}

::testing::AssertionResult y_label(const DecodedImage& image, const std::string& label,
                                   double value) {
  return label_at(image, label, kX0 - 10 - plot::text_width(label),
                  kError.at(value) - plot::kLabelHeight / 2);
}

// A marker of colour `c` whose pixels within 8 of (cx, cy) span a box centred there (the square,
// circle and triangle all span 9 to 11 pixels each way); a filled one also covers its centre.
::testing::AssertionResult marker_at(const DecodedImage& image, int cx, int cy,
                                     const std::array<int, 3>& c, bool filled) {
  int left = cx + 9, right = cx - 9, top = cy + 9, bottom = cy - 9, count = 0;
  for (int y = cy - 8; y <= cy + 8; ++y)
    for (int x = cx - 8; x <= cx + 8; ++x) {
      if (!is(image, x, y, c)) continue;
      ++count;
      left = std::min(left, x), right = std::max(right, x), top = std::min(top, y),
      bottom = std::max(bottom, y);
    }
  if (count < 16)
    return ::testing::AssertionFailure()
           << "no marker at (" << cx << ", " << cy << "): " << count << " pixels";
  if (std::abs(left + right - 2 * cx) > 2 || std::abs(top + bottom - 2 * cy) > 2)
    return ::testing::AssertionFailure()
           << "the marker near (" << cx << ", " << cy << ") spans x " << left << ".." << right
           << ", y " << top << ".." << bottom;
  for (int y = cy - 1; filled && y <= cy + 1; ++y)
    for (int x = cx - 1; x <= cx + 1; ++x)
      if (!is(image, x, y, c))
        return ::testing::AssertionFailure()
               << "the marker at (" << cx << ", " << cy << ") is not filled";
  return ::testing::AssertionSuccess();
}

// Every pixel of colour `c` in the plot area belongs to a marker at one of `centres`.
::testing::AssertionResult only_near(const DecodedImage& image, const std::array<int, 3>& c,
                                     const std::vector<std::array<int, 2>>& centres) {
  for (int y = kY1; y <= kY0; ++y)
    for (int x = kX0; x <= kX1; ++x) {
      if (!is(image, x, y, c)) continue;
      const bool near = std::any_of(centres.begin(), centres.end(), [&](const auto& m) {
        return std::abs(x - m[0]) <= 7 && std::abs(y - m[1]) <= 7;
      });
      if (!near)
        return ::testing::AssertionFailure()
               << "a series pixel at (" << x << ", " << y << ") far from every marker";
    }
  return ::testing::AssertionSuccess();
}

std::array<int, 2> centre(const Sample& s) { return {kTime.at(s.ms), kError.at(s.error)}; }

::testing::AssertionResult axes(const DecodedImage& image) {
  if (auto r = dark_row(image, kY0, kX0, kX1); !r) return r;
  return dark_column(image, kX0, kY1, kY0);
}

::testing::AssertionResult labels(const DecodedImage& image) {
  const std::vector<std::pair<std::string, double>> x = {
      {"0.1", 0.1}, {"1", 1}, {"10", 10}, {"100", 100}, {"1000", 1000}};
  const std::vector<std::pair<std::string, double>> y = {
      {"1e-3", 1e-3}, {"0.01", 0.01}, {"0.1", 0.1}, {"1", 1}};
  for (const auto& [label, value] : x)
    if (auto r = x_label(image, label, value); !r) return r;
  for (const auto& [label, value] : y)
    if (auto r = y_label(image, label, value); !r) return r;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult markers(const DecodedImage& image) {
  const std::array<int, 3>* colours[] = {&kHighp, &kPerVertex, &kMediump, &kMediump};
  for (std::size_t i = 0; i < kSamples.size(); ++i) {
    const auto [cx, cy] = centre(kSamples[i]);
    if (auto r = marker_at(image, cx, cy, *colours[i], kSamples[i].form == ProgramForm::Source); !r)
      return r;
  }
  if (auto r = only_near(image, kHighp, {centre(kSamples[0])}); !r) return r;
  if (auto r = only_near(image, kPerVertex, {centre(kSamples[1])}); !r) return r;
  return only_near(image, kMediump, {centre(kSamples[2]), centre(kSamples[3])});
}

TEST(TradeoffPlot, DecodesAtItsSize) {
  const DecodedImage image = render(kSamples);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
}

TEST(TradeoffPlot, DrawsBothAxesAlongThePlotArea) {
  const DecodedImage image = render(kSamples);
  ASSERT_EQ(image.width, kWidth);
  EXPECT_TRUE(axes(image));
  EXPECT_TRUE(dark_row(image, kY0 - 1, kX0, kX1));  // two pixels wide
  EXPECT_TRUE(dark_column(image, kX0 - 1, kY1, kY0));
  EXPECT_FALSE(dark_row(image, kY0 + 2, kX0, kX1));  // and no wider: the area below is the labels'
  EXPECT_FALSE(dark_column(image, kX0 - 3, kY1, kY0));
}

TEST(TradeoffPlot, LabelsEveryDecadeOfBothAxes) {
  const DecodedImage image = render(kSamples);
  ASSERT_EQ(image.width, kWidth);
  EXPECT_TRUE(labels(image));
}

TEST(TradeoffPlot, PutsEachMarkerWhereTheLogScalesMapItsPoint) {
  const DecodedImage image = render(kSamples);
  ASSERT_EQ(image.width, kWidth);
  EXPECT_TRUE(markers(image));
}

TEST(TradeoffPlot, ChecksFailOnABlankImage) {
  const DecodedImage image = blank();
  ASSERT_EQ(image.width, kWidth);
  EXPECT_FALSE(axes(image));
  EXPECT_FALSE(labels(image));
  EXPECT_FALSE(markers(image));
}

TEST(TradeoffPlot, ChecksFailOnAPlotWithoutPoints) {
  std::vector<Point> points = points_of(kSamples);
  for (Point& p : points) p.measured = false;
  const DecodedImage image =
      decode_png(encode_png(tradeoff_plot(points, {0, 1, 2, 3}, ErrorMetric::Max)));
  ASSERT_EQ(image.width, kWidth);
  EXPECT_FALSE(axes(image));
  EXPECT_FALSE(labels(image));
  EXPECT_FALSE(markers(image));
}

TEST(TradeoffPlot, ChecksFailWhereAPointIsDrawnElsewhere) {
  auto moved = kSamples;
  moved[1].ms = 6.0;  // the per-vertex point, about 42 pixels to the right on the same axes
  const DecodedImage image = render(moved);
  ASSERT_EQ(image.width, kWidth);
  EXPECT_TRUE(axes(image));
  EXPECT_FALSE(markers(image));
  EXPECT_TRUE(marker_at(image, kTime.at(6.0), kError.at(0.02), kPerVertex, true));
}

}  // namespace
}  // namespace shadecheck::tradeoff
