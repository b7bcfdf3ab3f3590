#include "check/baseline.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <tuple>

#include <fmt/format.h>

#include "check/verdict.h"

namespace shadecheck::check {
namespace {

constexpr std::uintmax_t kMaxBaselineBytes = std::uintmax_t{16} << 20;

bool known_verdict(const std::string& name) {
  for (int v = 0; v <= static_cast<int>(Verdict::Unsupported); ++v)
    if (name == to_string(static_cast<Verdict>(v))) return true;
  return false;
}

}  // namespace

std::string baseline_text(const CheckResult& result) {
  std::vector<std::tuple<std::string, std::string, std::string>> lines;
  for (const ProgramRun& run : result.runs)
    lines.emplace_back(run.program, runner::to_string(run.backend),
                       to_string(run.judgement.verdict));
  std::sort(lines.begin(), lines.end());
  std::string text =
      "# shadecheck check baseline: PROGRAM BACKEND VERDICT, one run a line.\n"
      "# `check --baseline FILE` accepts a run that fails with the verdict listed here.\n";
  for (const auto& [program, backend, verdict] : lines)
    text += fmt::format("{} {} {}\n", program, backend, verdict);
  return text;
}

std::optional<Baseline> read_baseline(const std::filesystem::path& path, Diagnostics& diags) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diags.error(file, 0, 0, "baseline", "no such file (or not a regular file)");
    return std::nullopt;
  }
  if (std::filesystem::file_size(path, ec) > kMaxBaselineBytes) {
    diags.error(file, 0, 0, "baseline",
                fmt::format("larger than {} MiB: not a baseline", kMaxBaselineBytes >> 20));
    return std::nullopt;
  }
  Baseline baseline{file, {}};
  std::map<std::pair<std::string, std::string>, int> seen;
  std::ifstream in(path);
  std::string text;
  bool ok = true;
  for (int line = 1; std::getline(in, text); ++line) {
    const auto hash = text.find('#');
    std::istringstream fields(text.substr(0, hash));
    BaselineEntry entry;
    entry.line = line;
    std::string extra;
    if (!(fields >> entry.program)) continue;  // blank or a comment
    if (!(fields >> entry.backend >> entry.verdict) || (fields >> extra)) {
      diags.error(file, line, 1, "baseline", "expected PROGRAM BACKEND VERDICT");
      ok = false;
      continue;
    }
    if (!known_verdict(entry.verdict)) {
      diags.error(file, line, 1, "baseline", fmt::format("unknown verdict '{}'", entry.verdict));
      ok = false;
      continue;
    }
    const auto [it, fresh] = seen.emplace(std::pair{entry.program, entry.backend}, line);
    if (!fresh) {
      diags.error(file, line, 1, "baseline",
                  fmt::format("{} on {} is already listed at line {}", entry.program, entry.backend,
                              it->second));
      ok = false;
      continue;
    }
    baseline.entries.push_back(entry);
  }
  if (!ok) return std::nullopt;
  return baseline;
}

BaselineSummary apply_baseline(const Baseline& baseline, CheckResult& result) {
  std::map<std::pair<std::string, std::string>, const BaselineEntry*> listed;
  for (const BaselineEntry& e : baseline.entries) listed[{e.program, e.backend}] = &e;
  BaselineSummary summary;
  std::map<std::pair<std::string, std::string>, bool> matched;
  for (ProgramRun& run : result.runs) {
    const std::pair key{run.program, std::string(runner::to_string(run.backend))};
    const auto it = listed.find(key);
    if (it == listed.end()) continue;
    matched[key] = true;
    const std::string verdict(to_string(run.judgement.verdict));
    const bool expected_to_fail = it->second->verdict != "pass";
    if (expected_to_fail && verdict == it->second->verdict) {
      run.baseline = "expected-fail";
      ++summary.expected_failures;
    } else if (expected_to_fail && run.judgement.verdict == Verdict::Pass) {
      run.baseline = "unexpected-pass";
      ++summary.unexpected_passes;
    }
  }
  for (const BaselineEntry& e : baseline.entries)
    if (!matched.count({e.program, e.backend})) summary.unmatched.push_back(e);
  return summary;
}

bool fails_check(const ProgramRun& run, bool strict) {
  if (run.baseline == "expected-fail") return false;
  if (run.baseline == "unexpected-pass") return strict;
  return is_failure(run.judgement.verdict);
}

}  // namespace shadecheck::check
