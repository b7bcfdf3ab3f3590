// check --report's index.html read back as a browser would get it: its data holds every run of
// results.json with the same verdicts, and each run's pixel file holds the frame the reason
// speaks of. The browser test (tests/browser/) drives the page itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include "../e2e/run_cli.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_cli;

nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const auto from = page.find(open);
  if (from == std::string::npos) return nullptr;
  const auto start = from + open.size();
  const auto end = page.find("</script>", start);
  return nlohmann::json::parse(page.substr(start, end - start), nullptr, false);
}

std::vector<unsigned char> unbase64(const std::string& text) {
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) continue;
    value = (value << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xFF));
    }
  }
  return out;
}

// One plane of a pixel file, `count` floats.
std::vector<float> plane(const std::string& file_text, const std::string& name, std::size_t count) {
  // Found by hand: std::regex recurses per character, and a plane is megabytes long.
  const std::string key = "\"" + name + "\": \"";
  const auto at = file_text.find(key);
  if (at == std::string::npos) return {};
  const auto start = at + key.size();
  const auto end = file_text.find('"', start);
  if (end == std::string::npos) return {};
  const auto packed = unbase64(file_text.substr(start, end - start));
  std::vector<unsigned char> shuffled(count * 4);
  uLongf size = static_cast<uLongf>(shuffled.size());
  if (uncompress(shuffled.data(), &size, packed.data(), static_cast<uLong>(packed.size())) !=
          Z_OK ||
      size != shuffled.size())
    return {};
  std::vector<float> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < 4; ++k) bits |= std::uint32_t{shuffled[k * count + i]} << (8 * k);
    std::memcpy(&out[i], &bits, 4);
  }
  return out;
}

TEST(HtmlReport, PageHoldsEveryRunOfResultsJsonAndItsPixels) {
  const std::string dir = test::make_temp_dir();
  const auto run = run_cli({"check", "tests/check_cases/clamp_dropped", "--backend", "all",
                            "--report", dir + "/report"});
  ASSERT_EQ(run.exit_code, 1) << run.err;
  const auto data = page_data(read_file(dir + "/report/index.html"));
  ASSERT_TRUE(data.is_object()) << "index.html has no readable data";
  const auto results = nlohmann::json::parse(read_file(dir + "/report/results.json"));
  ASSERT_EQ(data["runs"].size(), results["results"].size());
  ASSERT_EQ(data["table"]["rows"].size(), results["results"].size());
  EXPECT_EQ(data["kind"], "check");
  EXPECT_NE(data["context"]["command_line"].get<std::string>().find("clamp_dropped"),
            std::string::npos);
  EXPECT_FALSE(data["context"]["backends"].empty());
  for (std::size_t i = 0; i < data["runs"].size(); ++i) {
    const auto& view = data["runs"][i];
    const auto& result = results["results"][i];
    EXPECT_EQ(view["verdict"], result["verdict"]);
    EXPECT_EQ(data["table"]["rows"][i]["verdict"], result["verdict"]);
    const std::string id = view["id"];
    const std::string text = read_file(dir + "/report/" + id + ".pixels.js");
    ASSERT_EQ(text.rfind("shadecheckPixels(\"" + id + "\", ", 0), 0u) << id;
    const int w = view["width"], h = view["height"];
    const auto backend = plane(text, "backend", static_cast<std::size_t>(w * h * 4));
    ASSERT_FALSE(backend.empty()) << id << ": no backend plane of " << w << "x" << h;
    EXPECT_FALSE(plane(text, "exact", static_cast<std::size_t>(w * h * 4)).empty());
    EXPECT_FALSE(plane(text, "error", static_cast<std::size_t>(w * h)).empty());
    // The worst pixel the reason names, in the backend's plane at its coordinates.
    std::smatch m;
    const std::string reason = result["reason"];
    const std::regex worst(R"(at \((\d+), (\d+)\), has (\w+) (\S+) where)");
    ASSERT_TRUE(std::regex_search(reason, m, worst)) << reason;
    const int x = std::stoi(m[1].str()), y = std::stoi(m[2].str());
    EXPECT_EQ(view["worst"]["x"], x);
    EXPECT_EQ(view["worst"]["y"], y);
    const int channel = view["worst"]["channel"];
    const float value = backend[static_cast<std::size_t>(4 * (y * w + x) + channel)];
    EXPECT_NEAR(value, std::stod(m[4].str()), 5e-7) << id << " at (" << x << ", " << y << ")";
  }
}

TEST(HtmlReport, RunTableGoesToStandardOutput) {
  const auto run = run_cli({"check", "tests/check_cases/clamp_dropped", "--backend", "llvmpipe"});
  ASSERT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("clamp_dropped                    llvmpipe  fail-tolerance"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("1 run: 0 passed, 1 failed"), std::string::npos) << run.out;
  EXPECT_EQ(run.err.find("fail-tolerance"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace shadecheck
