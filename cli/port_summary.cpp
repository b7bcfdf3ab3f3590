#include "cli/port_summary.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shadecheck::cli {

std::size_t PortSummary::ported() const {
  std::size_t n = 0;
  for (const auto& e : entries) n += e.ported ? 1 : 0;
  return n;
}

std::size_t PortSummary::proven() const {
  std::size_t n = 0;
  for (const auto& e : entries) n += e.proven ? 1 : 0;
  return n;
}

std::size_t PortSummary::shaders_ported() const {
  std::size_t n = 0;
  for (const auto& e : entries) n += e.ported ? e.sources.size() : 0;
  return n;
}

std::size_t PortSummary::shaders_refused() const {
  std::size_t n = 0;
  for (const auto& e : entries) n += e.ported ? 0 : e.sources.size();
  return n;
}

std::map<std::string, std::size_t> PortSummary::refusals_by_rule() const {
  std::map<std::string, std::size_t> by_rule;
  for (const auto& e : entries) {
    if (!e.ported) ++by_rule[e.rule];
  }
  return by_rule;
}

void render_summary_text(const PortSummary& summary, std::ostream& out) {
  for (const auto& e : summary.entries) {
    if (e.ported && (!summary.proving || e.proven)) continue;
    std::string names;
    for (const auto& s : e.sources) names += (names.empty() ? "" : " + ") + s;
    if (e.ported)
      out << fmt::format("ported   {}: {}\n", names, e.proof);
    else
      out << fmt::format("refused  {}: {}\n", names, e.reason);
  }
  std::string rules;
  for (const auto& [rule, n] : summary.refusals_by_rule())
    rules += fmt::format("{}{} {}", rules.empty() ? ": " : ", ", n, rule);
  out << fmt::format(
      "{} units ({} shaders) to {}: {} ported ({} shaders), {} refused ({} shaders{})",
      summary.entries.size(), summary.shaders_ported() + summary.shaders_refused(), summary.target,
      summary.ported(), summary.shaders_ported(), summary.refused(), summary.shaders_refused(),
      rules);
  if (summary.proving) out << fmt::format(", {} proven", summary.proven());
  out << "\n";
}

std::string summary_json(const PortSummary& summary) {
  nlohmann::json units = nlohmann::json::array();
  for (const auto& e : summary.entries) {
    units.push_back({{"sources", e.sources},
                     {"outputs", e.outputs},
                     {"status", e.ported ? "ported" : "refused"},
                     {"rule", e.rule},
                     {"reason", e.reason}});
    if (summary.proving) {
      units.back()["proven"] = e.proven;
      units.back()["proof"] = e.proof;
    }
  }
  nlohmann::json doc = {{"target", summary.target},
                        {"counts",
                         {{"units", summary.entries.size()},
                          {"ported", summary.ported()},
                          {"refused", summary.refused()},
                          {"shaders_ported", summary.shaders_ported()},
                          {"shaders_refused", summary.shaders_refused()}}},
                        {"proving", summary.proving},
                        {"refusals_by_rule", summary.refusals_by_rule()},
                        {"units", units}};
  if (summary.proving) doc["counts"]["proven"] = summary.proven();
  return doc.dump(2) + "\n";
}

}  // namespace shadecheck::cli
