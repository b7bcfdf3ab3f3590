// What the commands that read shader files share: each file (or program) is a job in a worker
// process (isolation/worker_pool.h), so that a crash, a hang or a runaway allocation inside
// glslang, SPIRV-Tools or SPIRV-Cross costs that file alone, and --jobs spreads the files over
// the cores.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "isolation/fault_diagnostic.h"
#include "isolation/worker_pool.h"
#include "report/diagnostic.h"

namespace shadecheck::cli {

struct FileJobOptions {
  std::size_t jobs = 0;  // 0: one worker per available core
  double file_timeout = 10.0;
};

// Adds --jobs N and --file-timeout SECONDS to a command.
void add_file_job_options(CLI::App* command, FileJobOptions& options);

isolation::WorkerLimits worker_limits(const FileJobOptions& options);

// Runs glslang once on a small shader of each stage, so that the symbol tables it builds on
// first use are built once, before the workers are forked, and shared by all of them.
void warm_up_front_end();

}  // namespace shadecheck::cli
