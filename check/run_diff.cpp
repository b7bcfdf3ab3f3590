#include "check/run_diff.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "report/html_page.h"

namespace shadecheck::check {
namespace {

using nlohmann::json;
using Key = std::pair<std::string, std::string>;  // program, backend

// Figures below this are rounding-level, where a factor between two runs says nothing.
constexpr double kFloor = 1e-9;

std::map<Key, const json*> runs_of(const json& result) {
  std::map<Key, const json*> runs;
  for (const json& r : result["results"]) runs[{r["program"], r["backend"]}] = &r;
  return runs;
}

double figure(const json& run, const char* key) {
  if (!run.contains(key)) return 0.0;
  const json& value = run[key];
  if (value.is_number()) return value.get<double>();
  // max_bound_rgba: the largest of the four channels' bounds.
  if (value.is_array()) {
    double largest = 0.0;
    for (const json& v : value)
      if (v.is_number()) largest = std::max(largest, v.get<double>());
    return largest;
  }
  return 0.0;
}

bool moved(double before, double after, double threshold) {
  if (!(before > kFloor) || !(after > kFloor)) return false;
  return std::max(after / before, before / after) > 1.0 + threshold;
}

std::string what_changed(const RunDelta& d) {
  switch (d.change) {
    case RunChange::Added:
      return fmt::format("new run: {}", d.new_verdict);
    case RunChange::Removed:
      return fmt::format("no longer run (was {})", d.old_verdict);
    case RunChange::Moved:
      return fmt::format("{}: {:.3g} -> {:.3g} ({})", d.figure, d.old_value, d.new_value,
                         d.new_verdict);
    default:
      return d.old_verdict.empty() ? fmt::format("new run: {}", d.new_verdict)
                                   : fmt::format("{} -> {}", d.old_verdict, d.new_verdict);
  }
}

std::string summary_line(const RunDiff& diff) {
  std::map<RunChange, int> counts;
  for (const RunDelta& d : diff.deltas) ++counts[d.change];
  std::string line;
  for (const RunChange c : {RunChange::Regression, RunChange::Fixed, RunChange::Changed,
                            RunChange::Added, RunChange::Removed, RunChange::Moved}) {
    const bool plural = c == RunChange::Regression && counts[c] != 1;
    line += fmt::format("{}{} {}{}", line.empty() ? "" : ", ", counts[c], to_string(c),
                        plural ? "s" : "");
  }
  return fmt::format("{}, {} unchanged", line, diff.unchanged);
}

}  // namespace

bool RunDiff::has_regression() const {
  return std::any_of(deltas.begin(), deltas.end(),
                     [](const RunDelta& d) { return d.change == RunChange::Regression; });
}

std::string_view to_string(RunChange change) {
  switch (change) {
    case RunChange::Regression:
      return "regression";
    case RunChange::Fixed:
      return "fixed";
    case RunChange::Changed:
      return "changed";
    case RunChange::Added:
      return "added";
    case RunChange::Removed:
      return "removed";
    case RunChange::Moved:
      return "moved";
  }
  return "changed";
}

RunDiff diff_results(const json& old_result, const json& new_result, const DiffOptions& options) {
  const auto before = runs_of(old_result);
  const auto after = runs_of(new_result);
  RunDiff diff;
  for (const auto& [key, run] : after) {
    RunDelta d;
    d.program = key.first;
    d.backend = key.second;
    d.new_verdict = (*run)["verdict"];
    d.reason = run->value("reason", "");
    const bool passes = d.new_verdict == "pass";
    const auto old = before.find(key);
    if (old == before.end()) {
      d.change = passes ? RunChange::Added : RunChange::Regression;
      diff.deltas.push_back(d);
      continue;
    }
    d.old_verdict = (*old->second)["verdict"];
    const bool passed = d.old_verdict == "pass";
    if (d.old_verdict != d.new_verdict) {
      d.change = passed ? RunChange::Regression : (passes ? RunChange::Fixed : RunChange::Changed);
      diff.deltas.push_back(d);
      continue;
    }
    bool reported = false;
    for (const auto& [name, key_name] :
         {std::pair{"max_abs_error", "max_abs_error"}, std::pair{"max_bound", "max_bound_rgba"}}) {
      const double was = figure(*old->second, key_name), is = figure(*run, key_name);
      if (!reported && moved(was, is, options.threshold)) {
        d.change = RunChange::Moved;
        d.figure = name;
        d.old_value = was;
        d.new_value = is;
        diff.deltas.push_back(d);
        reported = true;
      }
    }
    if (!reported) ++diff.unchanged;
  }
  for (const auto& [key, run] : before) {
    if (after.count(key) != 0) continue;
    RunDelta d;
    d.change = RunChange::Removed;
    d.program = key.first;
    d.backend = key.second;
    d.old_verdict = (*run)["verdict"];
    diff.deltas.push_back(d);
  }
  std::stable_sort(
      diff.deltas.begin(), diff.deltas.end(), [](const RunDelta& a, const RunDelta& b) {
        return std::tie(a.change, a.program, a.backend) < std::tie(b.change, b.program, b.backend);
      });
  return diff;
}

std::string diff_text(const RunDiff& diff) {
  std::string out;
  for (const RunDelta& d : diff.deltas) {
    out += fmt::format("{:<32} {:<9} {:<10} {}\n", d.program, d.backend, to_string(d.change),
                       what_changed(d));
    if (d.change == RunChange::Regression && !d.reason.empty())
      out += fmt::format("    {}\n", d.reason);
  }
  return out + summary_line(diff) + "\n";
}

json diff_json(const RunDiff& diff) {
  json changes = json::array();
  for (const RunDelta& d : diff.deltas) {
    json c = {{"change", to_string(d.change)},
              {"program", d.program},
              {"backend", d.backend},
              {"old_verdict", d.old_verdict.empty() ? json(nullptr) : json(d.old_verdict)},
              {"new_verdict", d.new_verdict.empty() ? json(nullptr) : json(d.new_verdict)}};
    if (d.change == RunChange::Moved)
      c["figure"] = {{"name", d.figure}, {"old", d.old_value}, {"new", d.new_value}};
    if (d.change == RunChange::Regression) c["reason"] = d.reason;
    changes.push_back(c);
  }
  return {
      {"changes", changes}, {"unchanged", diff.unchanged}, {"regression", diff.has_regression()}};
}

std::string diff_markdown(const RunDiff& diff) {
  std::string out = "| program | backend | change | what |\n|---|---|---|---|\n";
  for (const RunDelta& d : diff.deltas)
    out += fmt::format("| {} | {} | {} | {} |\n", d.program, d.backend, to_string(d.change),
                       what_changed(d));
  return out + "\n" + summary_line(diff) + "\n";
}

std::string diff_html(const RunDiff& diff) {
  std::string rows;
  for (const RunDelta& d : diff.deltas)
    rows += fmt::format("<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                        to_string(d.change), escape_html(d.program), escape_html(d.backend),
                        to_string(d.change), escape_html(what_changed(d)));
  return fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>shadecheck diff</title>\n"
      "<style>body{{font-family:sans-serif}}table{{border-collapse:collapse}}"
      "td,th{{border:1px solid #ccc;padding:2px 8px}}.regression{{background:#fdd}}"
      ".fixed{{background:#dfd}}</style></head><body>\n<table>\n"
      "<tr><th>program</th><th>backend</th><th>change</th><th>what</th></tr>\n{}</table>\n"
      "<p>{}</p>\n</body></html>\n",
      rows, escape_html(summary_line(diff)));
}

}  // namespace shadecheck::check
