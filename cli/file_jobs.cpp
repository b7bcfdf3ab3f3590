#include "cli/file_jobs.h"

#include "validator/linter.h"

namespace shadecheck::cli {

void add_file_job_options(CLI::App* command, FileJobOptions& options) {
  command
      ->add_option("-j,--jobs", options.jobs,
                   "Worker processes (default: one per core); the output is the same for any N")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}));
  command
      ->add_option(
          "--file-timeout", options.file_timeout,
          "CPU seconds one file may take before it is reported as front-end-timeout (default 10)")
      ->check(CLI::Range(0.01, 3600.0));
}

isolation::WorkerLimits worker_limits(const FileJobOptions& options) {
  isolation::WorkerLimits limits;
  limits.workers = options.jobs > 0 ? options.jobs : isolation::available_cores();
  limits.cpu_seconds = options.file_timeout;
  // The wall-clock limit catches a job that blocks without using CPU; it leaves room for a
  // machine whose cores are shared with other work.
  limits.wall_seconds = 3.0 * options.file_timeout + 5.0;
  return limits;
}

void warm_up_front_end() {
  const validator::SourceFile vertex{"", "attribute vec4 p;\nvoid main() { gl_Position = p; }\n",
                                     validator::Stage::Vertex};
  const validator::SourceFile fragment{
      "", "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
      validator::Stage::Fragment};
  validator::lint_shader(vertex, {});
  validator::lint_shader(fragment, {});
}

}  // namespace shadecheck::cli
