// The report's PNG images: what report/png.h encodes, decoded again by libpng, pixel for pixel.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "png_decode.h"
#include "report/png.h"

namespace shadecheck::test {
namespace {

TEST(Png, AnEncodedImageDecodesToTheSamePixels) {
  Rgba8Image image;
  image.width = 5;
  image.height = 3;
  for (int i = 0; i < image.width * image.height * 4; ++i)
    image.pixels.push_back(static_cast<std::uint8_t>(i * 17 % 256));
  const DecodedImage back = decode_png(encode_png(image));
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(Png, WritePngWritesAFileThatDecodes) {
  Rgba8Image image;
  image.width = 2;
  image.height = 2;
  image.pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 255};
  const auto path = std::filesystem::temp_directory_path() /
                    ("shadecheck-png-test-" + std::to_string(::getpid()) + ".png");
  Diagnostics diags;
  ASSERT_TRUE(write_png(path, image, diags));
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::filesystem::remove(path);
  EXPECT_EQ(decode_png(bytes.str()).pixels, image.pixels);
}

TEST(Png, ToDisplayFlipsRowsClampsRoundsAndShowsNanAsCyan) {
  // Two rows from the bottom, as GL reads back: row 0 is the image's last row.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> rgba = {
      0.5F,          -1.0F,  2.0F, 0.0F, nan,  0.0F, 0.0F, 1.0F,   // bottom row
      1.0F / 255.0F, 0.998F, 0.0F, 1.0F, 0.0F, 0.0F, 0.0F, 1.0F};  // top row
  const DecodedImage back = decode_png(encode_png(to_display(rgba, 2, 2)));
  ASSERT_EQ(back.width, 2);
  EXPECT_EQ(pixel_at(back, 0, 1), (std::array<int, 4>{128, 0, 255, 255}));  // clamped, opaque
  EXPECT_EQ(pixel_at(back, 1, 1), (std::array<int, 4>{0, 255, 255, 255}));  // NaN
  EXPECT_EQ(pixel_at(back, 0, 0), (std::array<int, 4>{1, 254, 0, 255}));
  EXPECT_EQ(pixel_at(back, 1, 0), (std::array<int, 4>{0, 0, 0, 255}));
}

TEST(Png, TheHeatmapRampsBlackRedYellowWhiteAndMarksCoverageAndNan) {
  const float inf = std::numeric_limits<float>::infinity(),
              nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> error = {0.0F, 1.0F / 3.0F, 2.0F / 3.0F, 1.0F, 4.0F, inf, nan};
  const DecodedImage back = decode_png(encode_png(heatmap(error, 7, 1, 1.0)));
  ASSERT_EQ(back.width, 7);
  EXPECT_EQ(pixel_at(back, 0, 0), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(pixel_at(back, 1, 0), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel_at(back, 2, 0), (std::array<int, 4>{255, 255, 0, 255}));
  EXPECT_EQ(pixel_at(back, 3, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(pixel_at(back, 4, 0),
            (std::array<int, 4>{255, 255, 255, 255}));  // beyond the scale: white
  EXPECT_EQ(pixel_at(back, 5, 0), (std::array<int, 4>{255, 0, 255, 255}));  // coverage mismatch
  EXPECT_EQ(pixel_at(back, 6, 0), (std::array<int, 4>{0, 255, 255, 255}));  // NaN
}

TEST(Png, TheLegendRunsFromBlackToWhite) {
  const DecodedImage back = decode_png(encode_png(heatmap_legend(256, 4)));
  ASSERT_EQ(back.width, 256);
  ASSERT_EQ(back.height, 4);
  EXPECT_EQ(pixel_at(back, 0, 3), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(pixel_at(back, 255, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(pixel_at(back, 85, 2)[1], 0);  // a third of the way: still red, no green
  EXPECT_GT(pixel_at(back, 85, 2)[0], 250);
}

TEST(Png, GarbageDoesNotDecode) { EXPECT_EQ(decode_png("\x89PNG not really").width, 0); }

}  // namespace
}  // namespace shadecheck::test
