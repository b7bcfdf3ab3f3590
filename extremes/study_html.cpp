// The study's index.html: the table of cases, then each case's runs with their three images and
// the pixel inspector, drawn by report/html/page.js.
#include <fmt/format.h>

#include "check/report_html.h"
#include "extremes/study.h"
#include "report/atomic_file.h"

namespace shadecheck::extremes {

namespace {

std::string cell(const ProgramResult& p, runner::BackendKind kind) {
  for (const auto& b : p.backends) {
    if (b.backend != kind) continue;
    if (!b.ran) return "did not run";
    return fmt::format("{} ({:.2g}; NaN {})", to_string(b.verdict), b.census.max_error,
                       b.census.nan);
  }
  return "";
}

void add_runs(const CaseResult& c, const ProgramResult& p, nlohmann::json& runs,
              const std::filesystem::path& dir, Diagnostics& diags) {
  for (const auto& b : p.backends) {
    const auto id = image_stem(p.label, b.backend);
    const std::string title = fmt::format("{} on {}", p.label, runner::to_string(b.backend));
    nlohmann::json paragraphs = nlohmann::json::array();
    if (!b.ran) {
      paragraphs.push_back("Did not run: " + b.why_not);
      runs.push_back(
          {{"id", id}, {"title", title}, {"verdict", "did not run"}, {"paragraphs", paragraphs}});
      continue;
    }
    paragraphs.push_back(fmt::format("{} — {}. {}", c.spec.covers, to_string(c.verdict), c.reason));
    if (!b.run.judgement.reason.empty()) paragraphs.push_back(b.run.judgement.reason);
    paragraphs.push_back(
        fmt::format("Not finite in the backend's output: NaN at {} pixels, "
                    "infinity at {}; largest error {:.3g}.",
                    b.census.nan, b.census.inf, b.census.max_error));
    runs.push_back(
        check::run_view(b.run, id, title, std::string(to_string(b.verdict)), paragraphs));
    check::write_run_pixels(b.run, id, dir, diags);
  }
}

}  // namespace

void write_study_html(const StudyResult& result, const std::filesystem::path& dir,
                      const PageContext& context, Diagnostics& diags) {
  nlohmann::json data;
  data["kind"] = "extremes";
  data["summary"] = {fmt::format(
      "{} cases in {:.1f} s. Verdicts: conforms (within the derived bound wherever the result is "
      "defined), undefined (differs only where the spec leaves the result undefined), finding "
      "(differs beyond the derived bound, or did not run), reference-unstable (the double "
      "reference disagrees with itself).",
      result.cases.size(), result.wall_seconds)};
  nlohmann::json rows = nlohmann::json::array();
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& c : result.cases) {
    const auto first = c.original.backends.empty()
                           ? std::string()
                           : image_stem(c.original.label, c.original.backends.front().backend);
    rows.push_back({{"case", c.spec.name},
                    {"covers", c.spec.covers},
                    {"verdict", std::string(to_string(c.verdict))},
                    {"llvmpipe", cell(c.original, runner::BackendKind::Llvmpipe)},
                    {"softpipe", cell(c.original, runner::BackendKind::Softpipe)},
                    {"robust", c.robust_verdict ? std::string(to_string(*c.robust_verdict))
                                                : std::string(c.robust ? "did not run" : "")},
                    {"anchor", first}});
    add_runs(c, c.original, runs, dir, diags);
    if (c.robust) add_runs(c, *c.robust, runs, dir, diags);
  }
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& [k, label] :
       std::vector<std::pair<std::string, std::string>>{{"case", "case"},
                                                        {"covers", "covers"},
                                                        {"verdict", "verdict"},
                                                        {"llvmpipe", "llvmpipe"},
                                                        {"softpipe", "softpipe"},
                                                        {"robust", "robust variant"}})
    columns.push_back({{"key", k}, {"label", label}});
  data["table"] = {{"title", "Cases"},  {"columns", columns},
                   {"rows", rows},      {"filters", {"verdict"}},
                   {"search", "case"},  {"search_keys", {"case", "covers"}},
                   {"link_key", "case"}};
  data["runs_title"] = "Each case's runs";
  data["runs"] = runs;
  data["context"]["backends"] = nlohmann::json::array();
  for (const auto& info : result.runs_on)
    data["context"]["backends"].push_back(check::backend_facts(info));
  data["context"]["facts"]["wall seconds"] = result.wall_seconds;
  write_file_atomically(dir / "index.html",
                        html_page("Numerical stability at the extremes", data, context), diags);
}

}  // namespace shadecheck::extremes
