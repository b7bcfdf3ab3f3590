// `--format sarif` against the SARIF 2.1.0 schema (OASIS, sarif-schema-2.1.0.json): the
// required properties, the enumerations and the objects' property sets (the schema closes most
// objects with "additionalProperties": false), checked by hand so that no network is needed.
#include <map>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/sarif.h"
#include "run_cli.h"

namespace shadecheck::test {
namespace {

using nlohmann::json;
using Problems = std::vector<std::string>;

// The properties the schema defines for each object shadecheck writes.
const std::map<std::string, std::set<std::string>> kSchemaProperties = {
    {"sarifLog", {"$schema", "version", "runs", "inlineExternalProperties", "properties"}},
    {"run",
     {"tool",
      "invocations",
      "conversion",
      "language",
      "versionControlProvenance",
      "originalUriBaseIds",
      "artifacts",
      "logicalLocations",
      "graphs",
      "results",
      "automationDetails",
      "runAggregates",
      "baselineGuid",
      "redactionTokens",
      "defaultEncoding",
      "defaultSourceLanguage",
      "newlineSequences",
      "columnKind",
      "externalPropertyFileReferences",
      "threadFlowLocations",
      "taxonomies",
      "addresses",
      "translations",
      "policies",
      "webRequests",
      "webResponses",
      "specialLocations",
      "properties"}},
    {"tool", {"driver", "extensions", "properties"}},
    {"toolComponent",
     {"guid",
      "name",
      "organization",
      "product",
      "productSuite",
      "shortDescription",
      "fullDescription",
      "fullName",
      "version",
      "semanticVersion",
      "dottedQuadFileVersion",
      "releaseDateUtc",
      "downloadUri",
      "informationUri",
      "globalMessageStrings",
      "notifications",
      "rules",
      "taxa",
      "locations",
      "language",
      "contents",
      "isComprehensive",
      "localizedDataSemanticVersion",
      "minimumRequiredLocalizedDataSemanticVersion",
      "associatedComponent",
      "translationMetadata",
      "supportedTaxonomies",
      "properties"}},
    {"reportingDescriptor",
     {"id", "deprecatedIds", "guid", "deprecatedGuids", "name", "deprecatedNames",
      "shortDescription", "fullDescription", "messageStrings", "defaultConfiguration", "helpUri",
      "help", "relationships", "properties"}},
    {"multiformatMessageString", {"text", "markdown", "properties"}},
    {"result",
     {"ruleId",
      "ruleIndex",
      "rule",
      "kind",
      "level",
      "message",
      "analysisTarget",
      "locations",
      "guid",
      "correlationGuid",
      "occurrenceCount",
      "partialFingerprints",
      "fingerprints",
      "stacks",
      "codeFlows",
      "graphs",
      "graphTraversals",
      "relatedLocations",
      "suppressions",
      "baselineState",
      "rank",
      "attachments",
      "hostedViewerUri",
      "workItemUris",
      "provenance",
      "fixes",
      "taxa",
      "webRequest",
      "webResponse",
      "properties"}},
    {"message", {"text", "markdown", "id", "arguments", "properties"}},
    {"location",
     {"id", "physicalLocation", "logicalLocations", "message", "annotations", "relationships",
      "properties"}},
    {"physicalLocation", {"address", "artifactLocation", "region", "contextRegion", "properties"}},
    {"artifactLocation", {"uri", "uriBaseId", "index", "description", "properties"}},
    {"region",
     {"startLine", "startColumn", "endLine", "endColumn", "charOffset", "charLength", "byteOffset",
      "byteLength", "snippet", "message", "sourceLanguage", "properties"}},
};

void check_object(const json& j, const std::string& kind, const std::string& where, Problems& p) {
  if (!j.is_object()) {
    p.push_back(where + ": not an object");
    return;
  }
  for (const auto& [key, value] : j.items()) {
    if (!kSchemaProperties.at(kind).contains(key))
      p.push_back(where + ": " + kind + " has no property " + key);
  }
}

void check_positive_integer(const json& j, const std::string& key, const std::string& where,
                            Problems& p) {
  if (j.contains(key) && !(j[key].is_number_integer() && j[key].get<long>() >= 1))
    p.push_back(where + "." + key + ": not an integer >= 1");
}

void check_artifact_location(const json& a, const std::string& where, Problems& p) {
  check_object(a, "artifactLocation", where, p);
  if (a.contains("uri") && !a["uri"].is_string()) p.push_back(where + ".uri: not a string");
  // uri-reference (RFC 3986): no spaces or backslashes unescaped.
  if (a.contains("uri") && a["uri"].is_string() &&
      a["uri"].get<std::string>().find_first_of(" \\") != std::string::npos)
    p.push_back(where + ".uri: not a URI reference");
}

Problems sarif_problems(const json& log) {
  Problems p;
  check_object(log, "sarifLog", "log", p);
  if (p.size()) return p;
  if (log.value("version", "") != "2.1.0") p.push_back("version is not \"2.1.0\"");
  if (!log.contains("$schema") ||
      !std::regex_search(log["$schema"].get<std::string>(),
                         std::regex("sarif-(schema-)?2\\.1\\.0\\.json$")))
    p.push_back("$schema does not name the 2.1.0 schema");
  if (!log.contains("runs") || !log["runs"].is_array()) return p.push_back("runs is required"), p;
  for (std::size_t r = 0; r < log["runs"].size(); ++r) {
    const json& run = log["runs"][r];
    const std::string where = "runs[" + std::to_string(r) + "]";
    check_object(run, "run", where, p);
    if (!run.contains("tool")) p.push_back(where + ".tool is required");
    check_object(run["tool"], "tool", where + ".tool", p);
    const json& driver = run["tool"]["driver"];
    check_object(driver, "toolComponent", where + ".tool.driver", p);
    if (!driver.contains("name") || !driver["name"].is_string())
      p.push_back("driver.name is required");
    std::set<std::string> ids;
    const json rules = driver.contains("rules") ? driver["rules"] : json::array();
    for (std::size_t i = 0; i < rules.size(); ++i) {
      const std::string w = where + ".rules[" + std::to_string(i) + "]";
      check_object(rules[i], "reportingDescriptor", w, p);
      if (!rules[i].contains("id") || !rules[i]["id"].is_string())
        p.push_back(w + ".id is required");
      else if (!ids.insert(rules[i]["id"]).second)
        p.push_back(w + ".id repeats");
      if (rules[i].contains("shortDescription")) {
        check_object(rules[i]["shortDescription"], "multiformatMessageString",
                     w + ".shortDescription", p);
        if (!rules[i]["shortDescription"].contains("text"))
          p.push_back(w + ".shortDescription.text is required");
      }
    }
    if (run.contains("originalUriBaseIds")) {
      for (const auto& [id, base] : run["originalUriBaseIds"].items()) {
        check_artifact_location(base, where + ".originalUriBaseIds." + id, p);
        if (!base.value("uri", "").ends_with("/"))
          p.push_back("an originalUriBaseIds uri must end with '/'");
      }
    }
    const json results = run.contains("results") ? run["results"] : json::array();
    for (std::size_t i = 0; i < results.size(); ++i) {
      const json& res = results[i];
      const std::string w = where + ".results[" + std::to_string(i) + "]";
      check_object(res, "result", w, p);
      if (!res.contains("message") || !res["message"].contains("text"))
        p.push_back(w + ".message.text is required");
      else
        check_object(res["message"], "message", w + ".message", p);
      static const std::set<std::string> levels = {"none", "note", "warning", "error"};
      if (res.contains("level") && !levels.contains(res["level"].get<std::string>()))
        p.push_back(w + ".level");
      if (res.contains("ruleIndex")) {
        const auto index = res["ruleIndex"].get<long>();
        if (index < 0 || static_cast<std::size_t>(index) >= rules.size() ||
            rules[static_cast<std::size_t>(index)]["id"] != res["ruleId"])
          p.push_back(w + ".ruleIndex does not point at ruleId");
      }
      const json fingerprints =
          res.contains("partialFingerprints") ? res["partialFingerprints"] : json::object();
      for (const auto& [key, value] : fingerprints.items()) {
        if (!value.is_string()) p.push_back(w + ".partialFingerprints." + key + ": not a string");
      }
      const json locations = res.contains("locations") ? res["locations"] : json::array();
      for (const auto& loc : locations) {
        check_object(loc, "location", w + ".locations[]", p);
        const json& phys = loc["physicalLocation"];
        check_object(phys, "physicalLocation", w + ".physicalLocation", p);
        check_artifact_location(phys["artifactLocation"], w + ".artifactLocation", p);
        if (phys.contains("region")) {
          check_object(phys["region"], "region", w + ".region", p);
          check_positive_integer(phys["region"], "startLine", w + ".region", p);
          check_positive_integer(phys["region"], "startColumn", w + ".region", p);
        }
      }
    }
  }
  return p;
}

json lint_sarif(const std::vector<std::string>& files, int expected_exit,
                const std::string& cwd = SHADECHECK_SOURCE_DIR) {
  std::vector<std::string> args = {"lint", "--format", "sarif"};
  args.insert(args.end(), files.begin(), files.end());
  const auto run = run_cli(args, cwd);
  EXPECT_EQ(run.exit_code, expected_exit) << run.err;
  EXPECT_EQ(run.err, "");
  return json::parse(run.out);
}

TEST(Sarif, MeetsTheSchemasRequiredStructure) {
  const json log =
      lint_sarif({"tests/lint_cases/unused.bad.vert", "tests/lint_cases/packing-uniforms.bad.frag",
                  "tests/lint_cases/character-set.bad.frag"},
                 1);
  EXPECT_EQ(sarif_problems(log), Problems{});
  const json& results = log["runs"][0]["results"];
  ASSERT_EQ(results.size(), 6u);
  const json& first = results[0];
  EXPECT_EQ(first["ruleId"], "unused-attribute");
  EXPECT_EQ(first["level"], "warning");
  EXPECT_EQ(first["message"]["text"], "attribute 'a_Color' is declared but never used");
  const json& where = first["locations"][0]["physicalLocation"];
  EXPECT_EQ(where["artifactLocation"]["uri"], "tests/lint_cases/unused.bad.vert");
  EXPECT_EQ(where["region"]["startLine"], 1);
  EXPECT_EQ(where["region"]["startColumn"], 16);
  EXPECT_EQ(results[3]["level"], "error");
  EXPECT_EQ(log["runs"][0]["tool"]["driver"]["name"], "shadecheck");
}

TEST(Sarif, WholeFileDiagnosticHasNoRegion) {
  const json log = lint_sarif({"tests/lint_cases/packing-uniforms.bad.frag"}, 1);
  const json& where = log["runs"][0]["results"][0]["locations"][0]["physicalLocation"];
  EXPECT_EQ(where["artifactLocation"]["uri"], "tests/lint_cases/packing-uniforms.bad.frag");
  EXPECT_FALSE(where.contains("region"));
}

// Every id docs/rules.md lists is described, and rules[] (so every ruleIndex) does not depend on
// what a run found.
TEST(Sarif, RulesAreStableAndDescribed) {
  const json a = lint_sarif({"tests/lint_cases/unused.bad.vert"}, 0);
  const json b = lint_sarif({"tests/lint_cases/while-loop.bad.frag"}, 1);
  EXPECT_EQ(a["runs"][0]["tool"]["driver"]["rules"], b["runs"][0]["tool"]["driver"]["rules"]);
  std::set<std::string> described;
  for (const auto& r : a["runs"][0]["tool"]["driver"]["rules"]) {
    EXPECT_FALSE(r["shortDescription"]["text"].get<std::string>().empty()) << r["id"];
    described.insert(r["id"]);
  }
  const std::string rules_md = read_file(SHADECHECK_SOURCE_DIR "/docs/rules.md");
  const std::regex heading("\\n### `([a-z0-9-]+)`");
  int listed = 0;
  for (std::sregex_iterator it(rules_md.begin(), rules_md.end(), heading), end; it != end;
       ++it, ++listed) {
    EXPECT_TRUE(described.contains((*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_GT(listed, 15);
  for (const char* id : {"link-varying-type", "spirv-val", "input", "unused-uniform"})
    EXPECT_TRUE(described.contains(id)) << id;
}

// The fingerprint follows the finding's text, not its line number.
TEST(Sarif, FingerprintsSurviveALineShift) {
  const std::string dir = make_temp_dir();
  const std::string shader =
      "attribute vec4 a_Position;\nuniform vec3 u_Unused;\nuniform vec3 u_Spare;\n"
      "void main() { gl_Position = a_Position; }\n";
  write_file(dir + "/s.vert", shader);
  const json before = lint_sarif({"s.vert"}, 0, dir)["runs"][0]["results"];
  write_file(dir + "/s.vert", "// a comment above\n" + shader);
  const json after = lint_sarif({"s.vert"}, 0, dir)["runs"][0]["results"];
  ASSERT_EQ(before.size(), 2u);
  ASSERT_EQ(after.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(after[i]["locations"][0]["physicalLocation"]["region"]["startLine"],
              before[i]["locations"][0]["physicalLocation"]["region"]["startLine"].get<int>() + 1);
    EXPECT_EQ(after[i]["partialFingerprints"], before[i]["partialFingerprints"]);
  }
  EXPECT_NE(before[0]["partialFingerprints"], before[1]["partialFingerprints"]);
}

TEST(Sarif, IdenticalLinesGetDistinctFingerprints) {
  Diagnostics d;
  d.warning("nowhere.vert", 3, 1, "unused-uniform", "same");
  d.warning("nowhere.vert", 9, 1, "unused-uniform", "same");
  const auto f = diagnostic_fingerprints(d);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NE(f[0], f[1]);
}

TEST(Sarif, DiagnosticAboutNoFileHasNoLocation) {
  Diagnostics d;
  d.error("", 0, 0, "input", "4097 files given; the limit is 4096");
  d.add({Severity::Warning, "a dir/b%.frag", 2, 0, "brand-new-rule", "m"});
  const json log = to_sarif(d, "0.1.0");
  EXPECT_EQ(sarif_problems(log), Problems{});
  const json& results = log["runs"][0]["results"];
  EXPECT_FALSE(results[0].contains("locations"));
  EXPECT_EQ(results[1]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "a%20dir/b%25.frag");
  EXPECT_FALSE(results[1]["locations"][0]["physicalLocation"]["region"].contains("startColumn"));
  // An id outside the table still gets a rule, at the end.
  EXPECT_EQ(log["runs"][0]["tool"]["driver"]["rules"].back()["id"], "brand-new-rule");
}

TEST(Sarif, ValidateWritesSarifToo) {
  const auto ok = run_cli({"validate", "--format", "sarif", "shaders"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  const json log = json::parse(ok.out);
  EXPECT_EQ(sarif_problems(log), Problems{});
  EXPECT_EQ(log["runs"][0]["results"].size(), 0u);

  const auto bad = run_cli({"validate", "--format", "sarif", "shaders/errata"});
  const json errata = json::parse(bad.out);
  EXPECT_EQ(sarif_problems(errata), Problems{});
  EXPECT_FALSE(errata["runs"][0]["results"].empty());
}

}  // namespace
}  // namespace shadecheck::test
