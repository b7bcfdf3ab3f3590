// validator/source: a shader that is not well-formed UTF-8 (Unicode Table 3-7) is refused with the
// line and column of its first bad byte, and a path that is not a regular file is refused by kind,
// before anything is opened.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "validator/source.h"

namespace shadecheck::test {
namespace {

using validator::check_source_text;

// The one diagnostic check_source_text gave, as "line:column message [rule]".
std::string refusal(const std::string& text) {
  Diagnostics diags;
  const bool ok = check_source_text("s.frag", text, diags);
  if (ok) return diags.empty() ? "accepted" : "accepted with diagnostics";
  if (diags.items().size() != 1) return "several diagnostics";
  const Diagnostic& d = diags.items()[0];
  return std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.message + " [" + d.rule +
         "]";
}

const std::string kPrefix = "precision mediump float;\nvoid main() {\n  // ";
const std::string kSuffix = "\n}\n";
std::string shader_with(const std::string& bytes) { return kPrefix + bytes + kSuffix; }
const std::string kBadAt3x6 = "3:6 file is not valid UTF-8 [input]";

TEST(SourceUtf8, WellFormedSequencesAreAccepted) {
  for (const std::string s : {"caf\xC3\xA9", "\xE2\x82\xAC", "\xED\x9F\xBF", "\xEF\xBF\xBF",
                              "\xF0\x90\x80\x80", "\xF0\x9F\x98\x80", "\xF4\x8F\xBF\xBF"}) {
    EXPECT_EQ(refusal(shader_with(s)), "accepted") << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, OverlongFormsAreRefused) {
  for (const std::string s : {"\xC0\xAF", "\xC1\xBF", "\xE0\x80\xAF", "\xE0\x9F\xBF",
                              "\xF0\x80\x80\xAF", "\xF0\x8F\xBF\xBF", "\xF0\x89\x90\x96"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, SurrogatesAreRefused) {
  for (const std::string s : {"\xED\xA0\x80", "\xED\xAD\xBF", "\xED\xB0\x80", "\xED\xBF\xBF"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, CodePointsAboveU10FFFFAreRefused) {
  for (const std::string s : {"\xF4\x90\x80\x80", "\xF4\xBF\xBF\xBF", "\xF5\x80\x80\x80",
                              "\xF7\xBF\xBF\xBF", "\xF8\x88\x80\x80\x80", "\xFE", "\xFF"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
}

TEST(SourceUtf8, TruncatedSequencesAreRefused) {
  for (const std::string s : {"\xC3", "\xE2\x82", "\xF0\x9F\x98"}) {
    EXPECT_EQ(refusal(shader_with(s)), kBadAt3x6) << testing::PrintToString(s);
  }
  // Cut off by the end of the file.
  EXPECT_EQ(refusal("void main() {}\n\xF0\x9F\x98"), "2:1 file is not valid UTF-8 [input]");
}

TEST(SourceUtf8, StrayContinuationBytesAreRefused) {
  EXPECT_EQ(refusal(shader_with("\x80")), kBadAt3x6);
  EXPECT_EQ(refusal(shader_with("\xBF")), kBadAt3x6);
  // After a whole sequence, one more continuation byte: the column is that byte's.
  EXPECT_EQ(refusal(shader_with("\xC3\xA9\xA9")), "3:8 file is not valid UTF-8 [input]");
}

TEST(SourceUtf8, TheFirstBadByteIsReported) {
  EXPECT_EQ(refusal("\xF0\x89\x90\x96 void main() {}\n"), "1:1 file is not valid UTF-8 [input]");
  EXPECT_EQ(refusal("void main() {\n  float x\xE2\x82\xAC = 1.0; \xFF \xC0\n}\n"),
            "2:21 file is not valid UTF-8 [input]");
}

class SourceFileKind : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("shadecheck-source-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string load(const std::string& path) {
    Diagnostics diags;
    const auto source = validator::load_source(path, validator::Stage::Fragment, diags);
    if (source) return "loaded";
    return diags.items().size() == 1 ? diags.items()[0].message + " [" + diags.items()[0].rule + "]"
                                     : "?";
  }
  std::filesystem::path dir;
};

constexpr std::string_view kWhy =
    ", not a regular file: shadecheck reads only regular files, so that it never blocks "
    "or reads without end [input]";

// Were a FIFO opened, the test would block here: nothing writes to it.
TEST_F(SourceFileKind, AFifoIsRefusedUnread) {
  const std::string fifo = (dir / "pipe.frag").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  EXPECT_EQ(load(fifo), "is a FIFO" + std::string(kWhy));
}

TEST_F(SourceFileKind, ACharacterDeviceIsRefused) {
  EXPECT_EQ(load("/dev/zero"), "is a character device" + std::string(kWhy));
}

TEST_F(SourceFileKind, ASocketIsRefused) {
  const std::string path = (dir / "sock.frag").string();
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof(address.sun_path));
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0)
      << std::strerror(errno);
  EXPECT_EQ(load(path), "is a socket" + std::string(kWhy));
  close(fd);
}

TEST_F(SourceFileKind, ARegularFileThroughASymlinkIsRead) {
  const auto target = dir / "real.frag";
  {
    std::FILE* f = std::fopen(target.c_str(), "w");
    std::fputs("void main() {}\n", f);
    std::fclose(f);
  }
  std::filesystem::create_symlink(target, dir / "link.frag");
  EXPECT_EQ(load((dir / "link.frag").string()), "loaded");
}

}  // namespace
}  // namespace shadecheck::test
