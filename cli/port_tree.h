// `shadecheck port DIR... --out-dir OUT`: a tree of shaders ported unit by unit (port_tree.cpp).
#pragma once

#include <string>
#include <vector>

#include "cli/file_jobs.h"
#include "validator/port.h"

namespace shadecheck::cli {

struct PortTreeArgs {
  std::vector<std::string> files;  // folders, and files, named on the command line
  std::string out_dir;
  std::string json;  // the summary as JSON, where set
  std::string stage;
  bool force = false;
  bool prove = false;  // draw each port beside its source (check/port_proof.h)
  std::string colour = "auto";
  validator::PortOptions options;
  FileJobOptions jobs;
};

// Exit 0 when every unit ported (and, with prove, was proven), 1 when any was refused or not
// proven (the others are written all the same),
// 2 for a usage error, a file in OUT the port did not write, or an output it could not write.
int run_port_tree(const PortTreeArgs& args);

}  // namespace shadecheck::cli
