#include "program_copy.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "run_cli.h"

namespace shadecheck::test {

namespace fs = std::filesystem;

std::string copy_program(const std::string& name, const std::vector<Edit>& edits, std::string dir) {
  return copy_program_from("shaders", name, edits, std::move(dir));
}

std::string copy_example(const std::string& name, const std::vector<Edit>& edits) {
  const std::string dir = copy_program_from("shaders/examples", name, edits, "");
  for (const auto& e : fs::directory_iterator(fs::path(SHADECHECK_SOURCE_DIR) / "shaders/examples"))
    if (e.path().extension() == ".obj" || e.path().extension() == ".png")
      fs::copy_file(e.path(), fs::path(dir) / e.path().filename());
  return dir;
}

std::string copy_program_from(const std::string& folder, const std::string& name,
                              const std::vector<Edit>& edits, std::string dir) {
  if (dir.empty()) dir = make_temp_dir();
  for (const char* ext : {".vert", ".frag", ".scene.toml"}) {
    std::string text =
        read_file(std::string(SHADECHECK_SOURCE_DIR) + "/" + folder + "/" + name + ext);
    for (const Edit& e : edits) {
      if (e.file != ext) continue;
      const auto at = text.find(e.from);
      EXPECT_NE(at, std::string::npos) << name << ext << " has no \"" << e.from << "\"";
      if (at != std::string::npos) text.replace(at, e.from.size(), e.to);
    }
    write_file(dir + "/" + name + ext, text);
  }
  return dir;
}

std::vector<std::string> chapter_programs() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const std::string file = e.path().filename().string();
    const std::string suffix = ".scene.toml";
    if (file.size() > suffix.size() && file.ends_with(suffix))
      names.push_back(file.substr(0, file.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

Edit scale_frag_colour(const std::string& name, double scale) {
  const std::string text =
      read_file(std::string(SHADECHECK_SOURCE_DIR) + "/shaders/" + name + ".frag");
  const std::string key = "gl_FragColor = ";
  const auto at = text.find(key);
  const auto end = at == std::string::npos ? at : text.find(';', at);
  EXPECT_NE(end, std::string::npos) << name << ".frag writes no gl_FragColor";
  if (end == std::string::npos) return {".frag", key, key};
  const std::string value = text.substr(at + key.size(), end - at - key.size());
  return {
      ".frag", text.substr(at, end - at + 1),
      fmt::format("{}({}) * vec4({:.6f}, {:.6f}, {:.6f}, 1.0);", key, value, scale, scale, scale)};
}

CheckRun check_with_json(const std::vector<std::string>& args, int expected_exit) {
  const std::string json = make_temp_dir() + "/results.json";
  std::vector<std::string> all = {"check"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--json", json});
  const CliRun run = run_cli(all);
  EXPECT_EQ(run.exit_code, expected_exit) << run.out << run.err;
  CheckRun out{nlohmann::json::object(), run.out, run.err};
  if (fs::exists(json)) out.json = nlohmann::json::parse(read_file(json));
  return out;
}

nlohmann::json result_for(const nlohmann::json& j, const std::string& program,
                          const std::string& backend) {
  if (j.contains("results"))
    for (const auto& r : j["results"])
      if (r["program"] == program && r["backend"] == backend) return r;
  ADD_FAILURE() << "no result for " << program << " on " << backend;
  return nullptr;
}

bool text_has_verdict(const std::string& text, const std::string& program,
                      const std::string& backend, const std::string& verdict) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, second, third;
    words >> first >> second >> third;
    if (first == program && second == backend && third == verdict) return true;
  }
  return false;
}

}  // namespace shadecheck::test
