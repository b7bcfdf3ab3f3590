// The catalogue: at least twenty cases, every one readable, every family of extreme input covered;
// a bad entry costs that entry only.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "extremes/catalogue.h"
#include "run_cli.h"
#include "scene/scene_reader.h"

namespace shadecheck::extremes {
namespace {

const std::filesystem::path kCatalogue =
    std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders" / "extremes";

std::string shown(const Diagnostics& diags) {
  std::string s;
  for (const auto& d : diags.items()) s += d.rule + ": " + d.message + "\n";
  return s;
}

TEST(Catalogue, HasAtLeastTwentyCasesAndEverySceneReads) {
  Diagnostics diags;
  const auto catalogue = read_catalogue(kCatalogue, diags);
  ASSERT_TRUE(catalogue);
  EXPECT_TRUE(diags.empty()) << shown(diags);
  EXPECT_GE(catalogue->cases.size(), 20u);
  for (const auto& c : catalogue->cases) {
    Diagnostics scene_diags;
    EXPECT_TRUE(scene::read_scene(c.scene, scene_diags)) << c.name << "\n" << shown(scene_diags);
    if (c.robust && !c.robust->scene.empty()) {
      EXPECT_TRUE(scene::read_scene(c.robust->scene, scene_diags)) << c.name << " (robust)\n"
                                                                   << shown(scene_diags);
    }
    if (c.robust) {
      EXPECT_FALSE(c.robust->change.empty()) << c.name;
    }
  }
}

TEST(Catalogue, CoversEveryFamilyOfExtremeInput) {
  Diagnostics diags;
  const auto catalogue = read_catalogue(kCatalogue, diags);
  ASSERT_TRUE(catalogue);
  const char* items[] = {"zero-length normals",
                         "denormal normals",
                         "huge normals",
                         "exactly at a vertex",
                         "exactly at a fragment",
                         "light direction the host did not normalise",
                         "above 0",
                         "below 0",
                         "light colours above 1",
                         "light colours below 0",
                         "NaN in a uniform",
                         "infinity in a uniform",
                         "scale 1e-7",
                         "singular",
                         "mirror",
                         "non-uniform scale",
                         "translation 1e4",
                         "translation 1e6",
                         "translation 1e7",
                         "near and far planes",
                         "canvas edge",
                         "sub-pixel triangles",
                         "past 2^14 in mediump",
                         "specular exponent of 0",
                         "specular exponent of 1e4",
                         "cut-off of 0 degrees",
                         "cut-off of 90 degrees",
                         "huge attenuation",
                         "half vector of zero length",
                         "texture coordinates at 1e7"};
  for (const char* item : items) {
    const bool covered =
        std::any_of(catalogue->cases.begin(), catalogue->cases.end(),
                    [&](const Case& c) { return c.covers.find(item) != std::string::npos; });
    EXPECT_TRUE(covered) << "no case covers '" << item << "'";
  }
}

TEST(Catalogue, ABadEntryCostsThatEntryOnly) {
  const std::string dir = test::make_temp_dir();
  const std::string good = (kCatalogue / "normal_zero.scene.toml").string();
  test::write_file(
      dir + "/catalogue.toml",
      "[[case]]\nname = \"good\"\ncovers = \"x\"\nscene = \"" + good +
          "\"\n\n"
          "[[case]]\nname = \"bad\"\ncovers = \"x\"\nscene = \"missing.scene.toml\"\ncolour = 1\n\n"
          "[[case]]\nname = \"bad_robust\"\ncovers = \"x\"\nscene = \"" +
          good + "\"\nrobust = { host = \"sideways\", change = \"c\" }\n");
  Diagnostics diags;
  const auto catalogue = read_catalogue(dir, diags);
  ASSERT_TRUE(catalogue);
  ASSERT_EQ(catalogue->cases.size(), 1u);
  EXPECT_EQ(catalogue->cases[0].name, "good");
  const std::string text = shown(diags);
  EXPECT_NE(text.find("extremes-catalogue: case[1]: unknown key 'colour'"), std::string::npos)
      << text;
  EXPECT_NE(text.find("case[1].scene: scene file 'missing.scene.toml' not found"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("case[2].robust.host: expected \"camera-relative\", \"cofactor-normal-matrix\", "
                "\"unit-normals\" or \"cull-back-faces\", got \"sideways\""),
      std::string::npos)
      << text;
}

TEST(Catalogue, AnUnreadableCatalogueIsAnError) {
  Diagnostics diags;
  EXPECT_FALSE(read_catalogue(test::make_temp_dir() + "/nothing.toml", diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].rule, "extremes-catalogue");
}

}  // namespace
}  // namespace shadecheck::extremes
