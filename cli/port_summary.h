// The summary of `shadecheck port DIR --out-dir OUT`: each program or lone shader of the tree,
// ported or refused with its reason, as text (standard output) and JSON (--json FILE).
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace shadecheck::cli {

struct PortSummaryEntry {
  std::vector<std::string> sources;  // as named: a file, or FILE:LINE of a shader found in one
  std::vector<std::string> outputs;  // the ports written, relative to the output folder
  bool ported = false;
  std::string rule;    // of the first error, for a refusal
  std::string reason;  // the first error as the text diagnostics print it
  // With --prove: the proof's verdict (check/port_proof.h), for a unit that was ported.
  bool proven = false;
  std::string proof;
};

struct PortSummary {
  std::string target;
  bool proving = false;  // --prove was given
  std::vector<PortSummaryEntry> entries;
  std::size_t proven() const;
  std::size_t ported() const;
  std::size_t refused() const { return entries.size() - ported(); }
  std::size_t shaders_ported() const;
  std::size_t shaders_refused() const;
  std::map<std::string, std::size_t> refusals_by_rule() const;
};

// One line per refusal, then the counts: "12 units (20 shaders) to glsl330: 11 ported (18
// shaders), 1 refused (2 shaders: 1 port-lint)", with ", 11 proven" under
// --prove.
void render_summary_text(const PortSummary& summary, std::ostream& out);

std::string summary_json(const PortSummary& summary);

}  // namespace shadecheck::cli
