// `port DIR --out-dir OUT` on a generated tree with known refusals: the ports keep the folders,
// a refusal costs its unit alone, and the summary counts what happened.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace shadecheck::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVertex =
    "attribute vec4 a_Position;\nvarying vec4 v_Color;\n"
    "void main() {\n  v_Color = a_Position;\n  gl_Position = a_Position;\n}\n";
constexpr const char* kFragment =
    "precision mediump float;\nvarying vec4 v_Color;\n"
    "void main() {\n  gl_FragColor = v_Color;\n}\n";

std::string make_tree() {
  const fs::path root = make_temp_dir();
  fs::create_directories(root / "lit");
  fs::create_directories(root / "broken" / "deep");
  write_file((root / "lit" / "a.vert").string(), kVertex);
  write_file((root / "lit" / "a.frag").string(), kFragment);
  write_file((root / "lit" / "flat.frag").string(),
             "precision mediump float;\nuniform vec4 u_Color;\n"
             "void main() {\n  gl_FragColor = u_Color;\n}\n");
  // Refused: it does not compile.
  write_file((root / "broken" / "syntax.frag").string(),
             "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(1.0)\n}\n");
  // Refused: SPIRV-Cross would rename the uniform, which host code looks up by name.
  write_file((root / "broken" / "deep" / "sample.frag").string(),
             "precision mediump float;\nuniform float sample;\n"
             "void main() {\n  gl_FragColor = vec4(sample);\n}\n");
  write_file((root / "page.html").string(),
             std::string("<html><body>\n<script id=\"vs\" type=\"x-shader/x-vertex\">\n") +
                 kVertex + "</script>\n<script id=\"fs\" type=\"x-shader/x-fragment\">\n" +
                 kFragment + "</script>\n</body></html>\n");
  write_file((root / "notes.txt").string(), "not a shader\n");
  return root.string();
}

TEST(PortTree, SummaryCountsPortsAndRefusals) {
  const std::string tree = make_tree(), out = make_temp_dir();
  const std::string json = make_temp_dir() + "/summary.json";
  const CliRun run = run_cli({"port", tree, "--target", "glsl330", "--out-dir", out, "--json", json,
                              "--jobs", "2", "--color", "never"});
  EXPECT_EQ(run.exit_code, 1) << run.err;  // a refusal is a finding
  const auto doc = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(doc["target"], "glsl330");
  EXPECT_EQ(doc["counts"]["units"], 5);
  EXPECT_EQ(doc["counts"]["ported"], 3);
  EXPECT_EQ(doc["counts"]["refused"], 2);
  EXPECT_EQ(doc["counts"]["shaders_ported"], 5);
  EXPECT_EQ(doc["counts"]["shaders_refused"], 2);
  EXPECT_EQ(doc["refusals_by_rule"]["glsl-compile"], 1);
  EXPECT_EQ(doc["refusals_by_rule"]["port-interface"], 1);
  EXPECT_NE(run.out.find("5 units (7 shaders) to glsl330: 3 ported (5 shaders), 2 refused "
                         "(2 shaders: 1 glsl-compile, 1 port-interface)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("refused  " + tree + "/broken/deep/sample.frag: "), std::string::npos)
      << run.out;
  // The layout is kept; the refused units wrote nothing; the page's two shaders are a program.
  EXPECT_TRUE(fs::exists(fs::path(out) / "lit" / "a.vert"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "lit" / "a.frag"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "lit" / "flat.frag"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "broken"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "page.2.vert"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "page.10.frag"));
  EXPECT_NE(read_file(out + "/lit/a.frag").find("#version 330"), std::string::npos);
  // The refusals' errors are on standard error, as for files named outright.
  EXPECT_NE(run.err.find("[port-interface]"), std::string::npos) << run.err;

  // A second run may overwrite its own ports.
  const CliRun again = run_cli({"port", tree, "--target", "glsl330", "--out-dir", out});
  EXPECT_EQ(again.exit_code, 1) << again.err;
  EXPECT_NE(again.out.find("3 ported"), std::string::npos) << again.out;
}

TEST(PortTree, EveryUnitPortedExitsZero) {
  const std::string tree = make_tree(), out = make_temp_dir();
  fs::remove_all(fs::path(tree) / "broken");
  const CliRun run = run_cli({"port", tree, "--target", "essl300", "--out-dir", out});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("3 units (5 shaders) to essl300: 3 ported (5 shaders), 0 refused"),
            std::string::npos)
      << run.out;
}

TEST(PortTree, AFolderNeedsAnOutputFolder) {
  const CliRun run = run_cli({"port", make_tree(), "--target", "glsl330"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--out-dir"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck::test
