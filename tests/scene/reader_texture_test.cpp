// [texture] and material.source = "texture": generated textures texel by texel, a PNG read the
// way the host uploads it, and every way a textured scene can be wrong, at its line.
#include <gtest/gtest.h>

#include "report/png.h"
#include "scene_test_support.h"

namespace shadecheck::scene::testing {
namespace {

using Lines = std::vector<std::string>;

// kValidScene with a texture base colour, lit per fragment, and `texture` as its [texture].
std::string textured(std::string_view texture) {
  std::string text =
      edited("color = [1.0, 0.0, 0.0, 1.0]", "color = [1.0, 1.0, 1.0, 1.0]\nsource = \"texture\"");
  text = edited("evaluation = \"per-vertex\"", "evaluation = \"per-fragment\"", text);
  return text + "[texture]\n" + std::string(texture);
}

std::array<int, 4> texel(const TextureImage& image, int i, int j) {
  const std::size_t at = (static_cast<std::size_t>(j) * image.width + i) * 4;
  return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2], image.rgba[at + 3]};
}

TEST(SceneReaderTexture, CheckerboardAndGradientTexelByTexel) {
  SceneDir dir;
  auto scene = dir.read(textured(
      "source = \"checkerboard\"\nwidth = 8\nheight = 4\nsquares = 2\n"
      "first_color = [1.0, 0.5, 0.0, 1.0]\nsecond_color = [0.0, 0.0, 1.0, 0.5]\n"
      "filter = \"linear\"\nwrap_s = \"clamp\"\nwrap_t = \"mirrored-repeat\"\nunit = 3\n"));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  const Texture& t = *scene->texture;
  EXPECT_EQ(t.filter, TextureFilter::Linear);
  EXPECT_EQ(t.wrap_s, TextureWrap::ClampToEdge);
  EXPECT_EQ(t.wrap_t, TextureWrap::MirroredRepeat);
  EXPECT_EQ(t.unit, 3);
  ASSERT_EQ(t.image->width, 8);
  ASSERT_EQ(t.image->height, 4);
  EXPECT_EQ(texel(*t.image, 0, 0), (std::array<int, 4>{255, 128, 0, 255}));
  EXPECT_EQ(texel(*t.image, 4, 0), (std::array<int, 4>{0, 0, 255, 128}));
  EXPECT_EQ(texel(*t.image, 4, 2), (std::array<int, 4>{255, 128, 0, 255}));
  scene = dir.read(textured("source = \"gradient\"\nwidth = 4\nheight = 1\n"));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  // White to opaque black, each texel the mix at its centre: 7/8, 5/8, 3/8, 1/8 of 255.
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(texel(*scene->texture->image, i, 0)[0], (std::array{223, 159, 96, 32})[i]) << i;
}

TEST(SceneReaderTexture, APngIsReadWithItsBottomRowAtTZero) {
  SceneDir dir;
  Rgba8Image png{2, 2, {10, 0, 0, 255, 20, 0, 0, 255, 30, 0, 0, 255, 40, 0, 0, 255}};  // top first
  Diagnostics written;
  ASSERT_TRUE(write_png(dir.path() / "t.png", png, written));
  auto scene = dir.read(textured("source = \"file\"\nfile = \"t.png\"\n"));
  ASSERT_TRUE(scene) << ::testing::PrintToString(shown(dir.diags));
  EXPECT_EQ(texel(*scene->texture->image, 0, 0)[0], 30);  // flip_y: the file's bottom row
  EXPECT_EQ(texel(*scene->texture->image, 1, 1)[0], 20);
  scene = dir.read(textured("source = \"file\"\nfile = \"t.png\"\nflip_y = false\n"));
  ASSERT_TRUE(scene);
  EXPECT_EQ(texel(*scene->texture->image, 0, 0)[0], 10);
}

TEST(SceneReaderTexture, BadFilesAreNamedAtTheFileKey) {
  SceneDir dir;
  dir.write("not.png", "GIF89a");
  EXPECT_FALSE(dir.read(textured("source = \"file\"\nfile = \"missing.png\"\n")));
  EXPECT_EQ(shown(dir.diags), Lines{"29:8 scene-texture-file texture.file: texture file "
                                    "'missing.png' does not exist"});
  EXPECT_FALSE(dir.read(textured("source = \"file\"\nfile = \"not.png\"\n")));
  ASSERT_EQ(dir.diags.items().size(), 1U);
  EXPECT_EQ(dir.diags.items()[0].rule, "scene-texture-file");
  EXPECT_NE(dir.diags.items()[0].message.find("is not a PNG libpng can read"), std::string::npos);
  // A chunk declaring 2 GB in a 47-byte file: refused before libpng allocates what it declares.
  std::string huge_chunk(
      "\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\0\x05\0\0\0\x03\x01\0\0\0\0"
      "\x73\x4d\xf8\x55\x7a\x54\x58\x74sPLT\0\0\0\0",
      47);
  dir.write("huge-chunk.png", huge_chunk);
  EXPECT_FALSE(dir.read(textured("source = \"file\"\nfile = \"huge-chunk.png\"\n")));
  EXPECT_EQ(
      shown(dir.diags),
      Lines{"29:8 scene-texture-file texture.file: texture file 'huge-chunk.png' is not a PNG "
            "libpng can read: its sPLT chunk at byte 33 declares 2052348020 bytes, more than "
            "the file holds"});
  std::filesystem::create_directory(dir.path() / "folder.png");
  EXPECT_FALSE(dir.read(textured("source = \"file\"\nfile = \"folder.png\"\n")));
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-texture-file");
}

TEST(SceneReaderTexture, KeysAndTablesThatDoNotGoTogether) {
  SceneDir dir;
  EXPECT_FALSE(dir.read(textured(
      "source = \"checkerboard\"\nfile = \"a.png\"\nsquares = 65\nunit = 8\nfilter = \"cubic\"\n"
      "coordinate_scale = 0.0\nwidth = 5000\n")));
  EXPECT_EQ(shown(dir.diags),
            (Lines{"29:8 scene-inapplicable-key texture.file: only source = \"file\" reads a file",
                   "34:9 scene-out-of-range texture.width: must be in 1..4096, got 5000",
                   "30:11 scene-out-of-range texture.squares: must be in 1..4096 (the texture's "
                   "smaller side), got 65",
                   "32:10 scene-invalid-value texture.filter: expected \"nearest\" or "
                   "\"linear\", got \"cubic\"",
                   "31:8 scene-out-of-range texture.unit: must be in 0..7, got 8",
                   "33:20 scene-out-of-range texture.coordinate_scale: must be non-zero and in "
                   "-1e7..1e7, got 0"}));
  // A texture base colour without a table, a table without one, and per-vertex lighting.
  EXPECT_FALSE(dir.read(
      edited("[texture]\nsource = \"gradient\"\n", "", textured("source = \"gradient\"\n"))));
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-missing-field");
  EXPECT_FALSE(dir.read(std::string(kValidScene) + "[texture]\nsource = \"gradient\"\n"));
  EXPECT_EQ(dir.diags.items().at(0).rule, "scene-inapplicable-key");
  EXPECT_FALSE(
      dir.read(edited("\"per-fragment\"", "\"per-vertex\"", textured("source = \"gradient\"\n"))));
  EXPECT_EQ(shown(dir.diags), Lines{"25:14 scene-invalid-value lighting.evaluation: a texture's "
                                    "base colour is lit per fragment (\"per-fragment\")"});
}

TEST(SceneReaderTexture, AMeshWithoutTextureCoordinatesIsNamed) {
  SceneDir dir;
  dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  EXPECT_FALSE(dir.read(edited("shape = \"cube\"", "shape = \"mesh\"\nfile = \"flat.obj\"",
                               textured("source = \"gradient\"\n"))));
  EXPECT_EQ(shown(dir.diags), Lines{"6:8 scene-mesh-file mesh file 'flat.obj' has no texture "
                                    "coordinates, which the texture is read at"});
}

}  // namespace
}  // namespace shadecheck::scene::testing
