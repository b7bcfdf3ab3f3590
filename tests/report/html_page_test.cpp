// index.html's page: the figures it carries come back whole whatever text they hold, and the
// pixel planes decode to the floats written, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <zlib.h>

#include "report/html_page.h"

namespace shadecheck {
namespace {

// The JSON between the data element's tags, as the browser hands it to JSON.parse.
nlohmann::json data_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const auto from = page.find(open);
  if (from == std::string::npos) return nullptr;
  const auto start = from + open.size();
  const auto end = page.find("</script>", start);
  if (end == std::string::npos) return nullptr;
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

TEST(HtmlPage, CarriesItsDataWholeWhateverTextItHolds) {
  const nlohmann::json data = {
      {"kind", "check"},
      {"runs", {{{"title", "</script><script>alert(1)</script>"}, {"reason", "<!-- @SCRIPT@"}}}}};
  const std::string page = html_page("a <b> & \"c\"", data, {"shadecheck check 'x y'", "v"});
  const auto back = data_of(page);
  ASSERT_TRUE(back.is_object()) << "the data element does not hold JSON";
  EXPECT_EQ(back["runs"], data["runs"]);
  EXPECT_EQ(back["context"]["command_line"], "shadecheck check 'x y'");
  EXPECT_EQ(back["title"], "a <b> & \"c\"");
  EXPECT_NE(page.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>"), std::string::npos);
  EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos);
  // The script went in once, where page.html has it, and not into the data.
  EXPECT_NE(page.find("shadecheckPixels"), std::string::npos);
  EXPECT_EQ(page.find("@SCRIPT@"), page.rfind("@SCRIPT@"));
}

TEST(HtmlPage, DataCheckFailsOnAPageWhoseDataIsCut) {
  const std::string page = html_page("t", {{"kind", "check"}}, {});
  const auto at = page.find("\"kind\"");
  ASSERT_NE(at, std::string::npos);
  std::string cut = page;
  cut.insert(at, "</script>");
  EXPECT_FALSE(data_of(cut).is_object());
}

TEST(HtmlPage, Base64IsRfc4648s) {
  const auto b64 = [](const std::string& s) {
    return base64(reinterpret_cast<const unsigned char*>(s.data()), s.size());
  };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

TEST(HtmlPage, FloatPlaneDecodesToTheSameBits) {
  std::vector<float> values;
  // As an image's plane: mostly the clear colour, then a smooth ramp.
  values.assign(4000, 0.0F);
  for (int i = 0; i < 1000; ++i) values.push_back(std::sin(0.01F * static_cast<float>(i)));
  values.push_back(std::numeric_limits<float>::infinity());
  values.push_back(-0.0F);
  values.push_back(std::numeric_limits<float>::quiet_NaN());
  values.push_back(std::numeric_limits<float>::denorm_min());
  const auto packed = unbase64(float_plane(values));
  std::vector<unsigned char> shuffled(values.size() * 4);
  uLongf size = static_cast<uLongf>(shuffled.size());
  ASSERT_EQ(uncompress(shuffled.data(), &size, packed.data(), static_cast<uLong>(packed.size())),
            Z_OK);
  ASSERT_EQ(size, shuffled.size());
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < 4; ++k) bits |= std::uint32_t{shuffled[k * n + i]} << (8 * k);
    std::uint32_t want = 0;
    std::memcpy(&want, &values[i], 4);
    ASSERT_EQ(bits, want) << "value " << i;
  }
  EXPECT_LT(packed.size(), values.size() * 4 / 2) << "a smooth plane should pack to under half";
}

}  // namespace
}  // namespace shadecheck
