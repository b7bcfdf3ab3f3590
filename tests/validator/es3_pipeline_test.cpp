// GLSL ES 3.00 sources through the compile and port pipeline: the lift to ES 3.10, SPIR-V, and
// SPIRV-Cross's text for each target, with the interface (locations, blocks, outputs) kept.
#include <gtest/gtest.h>

#include "validator/lift.h"
#include "validator/port.h"
#include "validator/spirv.h"

namespace shadecheck::validator {
namespace {

const SourceFile kVertex{"p.vert",
                         "#version 300 es\n"
                         "layout(location = 2) in vec4 a_Position;\n"
                         "layout(location = 0) in vec3 a_Normal;\n"
                         "uniform mat4 u_MvpMatrix;\n"
                         "layout(std140) uniform Light {\n"
                         "  vec3 u_LightDirection;\n"
                         "  vec3 u_LightColor;\n"
                         "};\n"
                         "out vec3 v_Color;\n"
                         "void main() {\n"
                         "  gl_Position = u_MvpMatrix * a_Position;\n"
                         "  float nDotL = max(dot(u_LightDirection, normalize(a_Normal)), 0.0);\n"
                         "  v_Color = u_LightColor * nDotL;\n"
                         "}\n",
                         Stage::Vertex};

const SourceFile kFragment{"p.frag",
                           "#version 300 es\n"
                           "precision mediump float;\n"
                           "in vec3 v_Color;\n"
                           "layout(location = 0) out vec4 outColor;\n"
                           "void main() {\n"
                           "  outColor = vec4(v_Color, 1.0);\n"
                           "}\n",
                           Stage::Fragment};

TEST(Es3Pipeline, LiftChangesOnlyTheVersionAndTheNamesEs310Adds) {
  const SourceFile src{"b.frag",
                       "#version 300 es\nprecision mediump float;\nout vec4 c;\n"
                       "float bitCount(float x) { return x; }\n"
                       "void main() { c = vec4(bitCount(1.0)); }\n",
                       Stage::Fragment};
  const auto lifted = lift_to_es310(src);
  EXPECT_EQ(lifted.text,
            "#version 310 es\nprecision mediump float;\nout vec4 c;\n"
            "float bitCount_(float x) { return x; }\n"
            "void main() { c = vec4(bitCount_(1.0)); }\n");
  EXPECT_EQ(lifted.renamed.at("bitCount_"), "bitCount");
}

TEST(Es3Pipeline, CompilesToValidSpirvWithNamesAndRelaxedPrecision) {
  for (const SourceFile* src : {&kVertex, &kFragment}) {
    Diagnostics diags;
    const auto module = compile_to_spirv(*src, {}, diags);
    ASSERT_TRUE(module) << src->path << ": " << diags.items().size() << " diagnostics";
    EXPECT_FALSE(diags.has_errors());
    const SpirvFacts facts = inspect_spirv(module->words);
    std::set<std::string> names;
    for (const auto& [id, name] : facts.names) names.insert(name);
    if (src == &kVertex) {
      EXPECT_TRUE(names.count("Light")) << "the block keeps its name";
    } else {
      EXPECT_TRUE(names.count("outColor"));
      EXPECT_FALSE(facts.relaxed_precision.empty());
    }
  }
}

TEST(Es3Pipeline, PortsKeepLocationsBlocksAndOutputs) {
  for (PortTarget target : {PortTarget::Glsl330, PortTarget::Glsl450, PortTarget::Essl300}) {
    Diagnostics diags;
    PortOptions options;
    options.target = target;
    const auto program = port_program(kVertex, kFragment, options, diags);
    ASSERT_TRUE(program) << to_string(target) << ": "
                         << (diags.empty() ? "" : diags.items()[0].message);
    const auto& vs = program->vertex.interface;
    EXPECT_EQ(vs.find(Storage::Attribute, "a_Position")->location, 2) << to_string(target);
    EXPECT_EQ(vs.find(Storage::Attribute, "a_Normal")->location, 0) << to_string(target);
    ASSERT_EQ(vs.blocks.size(), 1u);
    EXPECT_EQ(vs.blocks[0].name, "Light");
    EXPECT_EQ(vs.blocks[0].instance, "")
        << "host code looks up u_LightColor, not Light.u_LightColor";
    EXPECT_EQ(vs.blocks[0].layout, "std140");
    const auto* out = program->fragment.interface.find(Storage::Output, "outColor");
    ASSERT_NE(out, nullptr) << to_string(target);
    EXPECT_EQ(out->location, 0);
    EXPECT_NE(program->vertex.text.find("GLSL ES 3.00 vertex shader"), std::string::npos);
  }
}

TEST(Es3Pipeline, LegacyTargetsRefuseWhatTheyCannotSayByName) {
  Diagnostics diags;
  PortOptions options;
  options.target = PortTarget::Essl100;
  EXPECT_FALSE(port_shader(kVertex, options, diags));
  ASSERT_EQ(diags.count(Severity::Error), 1);
  EXPECT_EQ(diags.items()[0].rule, "port-inexpressible");
  EXPECT_NE(diags.items()[0].message.find("uniform block 'Light'"), std::string::npos);
}

TEST(Es3Pipeline, OneOutputBecomesGlFragColorInEssl100) {
  Diagnostics diags;
  PortOptions options;
  options.target = PortTarget::Essl100;
  const auto port = port_shader(kFragment, options, diags);
  ASSERT_TRUE(port) << (diags.empty() ? "" : diags.items()[0].message);
  EXPECT_NE(port->text.find("gl_FragColor = vec4(v_Color, 1.0);"), std::string::npos) << port->text;
  EXPECT_EQ(port->text.find("outColor ="), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::validator
