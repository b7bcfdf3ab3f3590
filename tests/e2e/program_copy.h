// Chapter programs copied into a fresh folder, with textual edits to their shaders or scene, for
// the end-to-end cases that break one thing and watch the check's verdict.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadecheck::test {

// One edit of a copied file: the first occurrence of `from` in the file ending in `file`
// (".vert", ".frag" or ".scene.toml") becomes `to`. An edit that finds nothing fails the test.
struct Edit {
  std::string file;
  std::string from;
  std::string to;
};

// Copies shaders/NAME.{vert,frag,scene.toml} into `dir` (made when empty), applying `edits`.
// Returns the folder.
std::string copy_program(const std::string& name, const std::vector<Edit>& edits = {},
                         std::string dir = "");

// The same from `folder` (relative to the repository), e.g. "shaders/examples".
std::string copy_program_from(const std::string& folder, const std::string& name,
                              const std::vector<Edit>& edits, std::string dir);

// An example of shaders/examples/, with every mesh file of that folder beside it.
std::string copy_example(const std::string& name, const std::vector<Edit>& edits = {});

// The chapter's programs, the stems of shaders/*.scene.toml in file-name order.
std::vector<std::string> chapter_programs();

// The fragment shader's `gl_FragColor = X;` as `gl_FragColor = (X) * vec4(s, s, s, 1.0);`: every
// colour channel scaled by `scale`, alpha kept.
Edit scale_frag_colour(const std::string& name, double scale);

// `check ARGS --json FILE`, expecting `expected_exit`; the parsed JSON, and the text it printed.
struct CheckRun {
  nlohmann::json json;
  std::string out;
  std::string err;
};
CheckRun check_with_json(const std::vector<std::string>& args, int expected_exit);

// The one result for `program` on `backend`; fails the test and returns null when absent.
nlohmann::json result_for(const nlohmann::json& j, const std::string& program,
                          const std::string& backend);

// Whether the check's text output has a line naming `program`, `backend` and `verdict`.
bool text_has_verdict(const std::string& text, const std::string& program,
                      const std::string& backend, const std::string& verdict);

}  // namespace shadecheck::test
