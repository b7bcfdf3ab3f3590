#include "run_cli.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>
#include <unistd.h>
#include <sys/wait.h>

namespace shadecheck::test {

namespace {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}
}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

namespace {
// The directories make_temp_dir() made, removed when the test process exits (a run of the suite
// makes thousands). Only by the process that made them: a forked child that exits normally must
// not take its parent's files.
class TempDirs {
 public:
  ~TempDirs() {
    if (::getpid() != owner_) return;
    for (const auto& d : dirs_) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
  void add(const std::string& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }

 private:
  pid_t owner_ = ::getpid();
  std::mutex mutex_;
  std::vector<std::string> dirs_;
};
}  // namespace

std::string make_temp_dir() {
  static TempDirs made;
  std::string pattern =
      (std::filesystem::temp_directory_path() / "shadecheck-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) return {};
  made.add(pattern);
  return pattern;
}

bool updating_goldens() {
  const char* v = std::getenv("SHADECHECK_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

CliRun run_cli(const std::vector<std::string>& args, const std::string& cwd) {
  std::vector<std::string> command{SHADECHECK_CLI};
  command.insert(command.end(), args.begin(), args.end());
  return run_command(command, cwd);
}

CliRun run_command(const std::vector<std::string>& args, const std::string& cwd) {
  static const std::string dir = make_temp_dir();
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  std::string command = "cd " + shell_quote(cwd) + " &&";
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(out) + " 2>" + shell_quote(err) + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = read_file(out);
  run.err = read_file(err);
  return run;
}

}  // namespace shadecheck::test
