// Which shaders of one file make programs (sources::pair_shaders): by name, never by order.
#include <gtest/gtest.h>

#include "sources/programs.h"

namespace shadecheck::sources {
namespace {

constexpr auto V = ShaderStage::Vertex;
constexpr auto F = ShaderStage::Fragment;

TEST(Pairing, NamesLoseTheirStageWords) {
  EXPECT_EQ(name_without_stage("VSHADER_SOURCE"), "source");
  EXPECT_EQ(name_without_stage("FSHADER_SOURCE"), "source");
  EXPECT_EQ(name_without_stage("pickingVertex"), "picking");
  EXPECT_EQ(name_without_stage("shader-fs"), "shader");
  EXPECT_EQ(name_without_stage("vsSource"), "source");
  EXPECT_EQ(name_without_stage("vertexShaderSource"), "shader_source");
  EXPECT_EQ(name_without_stage("fragmentshader"), "shader");
  EXPECT_NE(name_without_stage("SHADOW_VS"), name_without_stage("PICK_FS"));
}

TEST(Pairing, OneOfEachStageIsOneProgramWhateverTheNames) {
  const auto p = pair_shaders({{F, "a"}, {V, "b"}});
  ASSERT_EQ(p.programs.size(), 1u);
  EXPECT_EQ(p.programs[0].vertex, 1u);
  EXPECT_EQ(p.programs[0].fragment, 0u);
  EXPECT_TRUE(p.unpaired.empty());
}

TEST(Pairing, MoreArePairedByNameNotByOrder) {
  // In order, the shadow vertex shader would take the picking fragment shader after it.
  const auto p = pair_shaders({{V, "SHADOW_VSHADER"},
                               {V, "PICK_VSHADER"},
                               {F, "PICK_FSHADER"},
                               {F, "SHADOW_FSHADER"},
                               {F, "overlayFragment"}});
  ASSERT_EQ(p.programs.size(), 2u);
  EXPECT_EQ(p.programs[0].vertex, 0u);
  EXPECT_EQ(p.programs[0].fragment, 3u);
  EXPECT_EQ(p.programs[1].vertex, 1u);
  EXPECT_EQ(p.programs[1].fragment, 2u);
  ASSERT_EQ(p.unpaired.size(), 1u);
  EXPECT_EQ(p.unpaired[0].shader, 4u);
  EXPECT_EQ(p.unpaired[0].reason, "no vertex shader in the file is named like 'overlayFragment'");
}

TEST(Pairing, ANameThatComesRoundAgainPairsInTurn) {
  // A bundle of two modules, each with its VSHADER_SOURCE and FSHADER_SOURCE.
  const auto p = pair_shaders(
      {{V, "VSHADER_SOURCE"}, {F, "FSHADER_SOURCE"}, {F, "FSHADER_SOURCE"}, {V, "VSHADER_SOURCE"}});
  ASSERT_EQ(p.programs.size(), 2u);
  EXPECT_EQ(p.programs[0].vertex, 0u);
  EXPECT_EQ(p.programs[0].fragment, 1u);
  EXPECT_EQ(p.programs[1].vertex, 3u);
  EXPECT_EQ(p.programs[1].fragment, 2u);
  // Not alternating: which goes with which cannot be told.
  const auto mixed = pair_shaders(
      {{V, "VSHADER_SOURCE"}, {V, "VSHADER_SOURCE"}, {F, "FSHADER_SOURCE"}, {F, "FSHADER_SOURCE"}});
  EXPECT_TRUE(mixed.programs.empty());
  EXPECT_EQ(mixed.unpaired.size(), 4u);
}

TEST(Pairing, WhatCannotBePairedSaysWhy) {
  const auto alone = pair_shaders({{F, "pickingFragment"}});
  ASSERT_EQ(alone.unpaired.size(), 1u);
  EXPECT_EQ(alone.unpaired[0].reason, "the file holds no vertex shader");

  const auto nameless = pair_shaders({{V, ""}, {F, "a_fs"}, {F, "b_fs"}});
  EXPECT_TRUE(nameless.programs.empty());
  ASSERT_EQ(nameless.unpaired.size(), 3u);
  EXPECT_NE(nameless.unpaired[0].reason.find("has no name"), std::string::npos);

  const auto twice = pair_shaders({{V, "main_vs"}, {F, "main_fs"}, {F, "mainFragment"}});
  EXPECT_TRUE(twice.programs.empty());
  ASSERT_EQ(twice.unpaired.size(), 3u);
  EXPECT_NE(twice.unpaired[0].reason.find("cannot be told"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::sources
