// port_bench: porting all the chapter's programs to all five targets in one process, against
// the chain of command-line tools that does the same conversion, one process of each per file
// and target:
//
//  (a) in process: validator::port_program with -O for each of the 9 programs and 5 targets:
//      the GLSL ES 1.00 front end, lift, glslang to OpenGL SPIR-V, spirv-val, spirv-opt -O,
//      spirv-val, the name and precision checks, SPIRV-Cross, then the port's re-lint, glslang
//      compile and reflection, interface comparison, and glslang's link of the two ports.
//  (b) out of process: per shader and target, glslangValidator -G --aml --amb (on the lifted
//      text, written to a file before timing, since glslang makes no SPIR-V from #version 100),
//      spirv-val, spirv-opt -O and spirv-cross, each a process started and waited for.
//
// The driver's compile and link (runner::compile_and_link, which `shadecheck port` runs after
// these steps) is left out of both sides: the chain has nothing like it. The two are
// interleaved after warm-up rounds; medians and the ratio are printed. See bench/README.md.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "report/render.h"
#include "validator/lift.h"
#include "validator/port.h"
#include "validator/source.h"

namespace {

namespace fs = std::filesystem;
namespace sv = shadecheck::validator;
using Clock = std::chrono::steady_clock;

struct Program {
  sv::SourceFile vertex, fragment;
};

// The files (b) works on: the lifted text of one shader, and where its outputs go.
struct ChainFile {
  std::string lifted;  // <tmp>/<stem>.<vert|frag>: glslangValidator takes the stage from it
  std::string spv, opt, glsl;
  std::vector<std::string> cross_args;  // --version N --es|--no-es ...
};

std::vector<Program> load_programs(const fs::path& dir) {
  std::vector<std::string> stems;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".vert" &&
        fs::exists(fs::path(entry.path()).replace_extension(".frag")))
      stems.push_back(entry.path().stem().string());
  }
  std::sort(stems.begin(), stems.end());
  std::vector<Program> programs;
  for (const auto& stem : stems) {
    shadecheck::Diagnostics diags;
    auto vs = sv::load_source((dir / (stem + ".vert")).string(), std::nullopt, diags);
    auto fs_ = sv::load_source((dir / (stem + ".frag")).string(), std::nullopt, diags);
    if (vs && fs_) programs.push_back({std::move(*vs), std::move(*fs_)});
  }
  return programs;
}

const std::vector<sv::PortTarget> kTargets = {sv::PortTarget::Glsl120, sv::PortTarget::Glsl330,
                                              sv::PortTarget::Glsl450, sv::PortTarget::Essl100,
                                              sv::PortTarget::Essl300};

std::optional<std::string> run_in_process(const std::vector<Program>& programs) {
  for (const auto target : kTargets) {
    sv::PortOptions options;
    options.target = target;
    options.optimization = sv::Optimization::Performance;  // as the chain's spirv-opt -O
    for (const auto& p : programs) {
      shadecheck::Diagnostics diags;
      if (!sv::port_program(p.vertex, p.fragment, options, diags)) {
        for (const auto& d : diags.items()) {
          if (d.severity == shadecheck::Severity::Error) return shadecheck::format_diagnostic(d);
        }
        return p.vertex.path + ": failed without a diagnostic";
      }
    }
  }
  return std::nullopt;
}

// One process, stdout and stderr to /dev/null; its exit status, or -1 when it did not start.
int run(std::vector<std::string> args) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::optional<std::string> run_chain(const std::vector<ChainFile>& files) {
  for (const auto& f : files) {
    std::vector<std::vector<std::string>> steps = {
        {"glslangValidator", "-G", "--aml", "--amb", "-o", f.spv, f.lifted},
        {"spirv-val", "--target-env", "opengl4.5", f.spv},
        {"spirv-opt", "-O", "--target-env=opengl4.5", f.spv, "-o", f.opt},
        {"spirv-cross", f.opt, "--output", f.glsl}};
    steps.back().insert(steps.back().end(), f.cross_args.begin(), f.cross_args.end());
    for (auto& step : steps) {
      const int status = run(step);
      if (status != 0) return fmt::format("{} on {} exited {}", step[0], f.lifted, status);
    }
  }
  return std::nullopt;
}

std::vector<ChainFile> prepare_chain(const std::vector<Program>& programs, const fs::path& tmp) {
  std::vector<ChainFile> files;
  for (const auto target : kTargets) {
    for (const auto& p : programs) {
      for (const sv::SourceFile* s : {&p.vertex, &p.fragment}) {
        const std::string name = fs::path(s->path).filename().string();
        ChainFile f;
        f.lifted = (tmp / name).string();
        std::ofstream(f.lifted, std::ios::binary) << sv::lift_to_es310(*s).text;
        const std::string out = (tmp / (std::string(sv::to_string(target)) + "-" + name)).string();
        f.spv = out + ".spv";
        f.opt = out + ".opt.spv";
        f.glsl = out + ".glsl";
        f.cross_args = {"--version", std::to_string(sv::glsl_version(target)),
                        sv::is_es(target) ? "--es" : "--no-es", "--no-420pack-extension"};
        files.push_back(std::move(f));
      }
    }
  }
  return files;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

std::optional<int> count_arg(const char* text, int minimum) {
  int value = 0;
  const std::string_view s(text);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || end != s.data() + s.size() || value < minimum) return std::nullopt;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = fs::path(SHADECHECK_SOURCE_DIR) / "shaders";
  int rounds = 7, warmup = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if ((arg == "--rounds" || arg == "--warmup") && i + 1 < argc) {
      const auto n = count_arg(argv[++i], arg == "--rounds" ? 1 : 0);
      if (!n) {
        std::cerr << "port_bench: " << arg << " needs a whole number\n";
        return 2;
      }
      (arg == "--rounds" ? rounds : warmup) = *n;
    } else if (arg == "-h" || arg == "--help") {
      std::cout << "usage: port_bench [SHADERS_DIR] [--rounds N (7)] [--warmup N (1)]\n";
      return 0;
    } else if (!arg.starts_with("-")) {
      dir = arg;
    } else {
      std::cerr << "port_bench: unexpected argument '" << arg << "'\n";
      return 2;
    }
  }
  const auto programs = load_programs(dir);
  if (programs.empty()) {
    std::cerr << "port_bench: no programs (X.vert with X.frag) in " << dir.string() << "\n";
    return 2;
  }
  std::string pattern = (fs::temp_directory_path() / "port_bench-XXXXXX").string();
  const fs::path tmp = ::mkdtemp(pattern.data());
  const auto chain = prepare_chain(programs, tmp);
  const std::size_t ports = programs.size() * 2 * kTargets.size();
  std::cout << fmt::format(
                   "port_bench: {} programs in {}, {} targets: {} shader ports per sample\n",
                   programs.size(), dir.string(), kTargets.size(), ports)
            << fmt::format(
                   "  {} warm-up rounds, then {} measured rounds, interleaved a, b, a, b, ...\n",
                   warmup, rounds)
            << "  (a) in process: validator::port_program -O (front end, SPIR-V, SPIRV-Cross, "
               "re-lint, glslang\n"
               "      compile, reflection and interface check, glslang link)\n"
               "  (b) chain: glslangValidator -G --aml --amb, spirv-val, spirv-opt -O, spirv-cross "
               "per shader\n"
               "  both without the driver's compile and link (runner::compile_and_link)\n"
            << std::flush;

  std::vector<double> a_ms, b_ms;
  for (int round = 0; round < warmup + rounds; ++round) {
    auto start = Clock::now();
    if (auto failure = run_in_process(programs)) {
      std::cerr << "port_bench: (a) failed: " << *failure << "\n";
      return 1;
    }
    const double a = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    start = Clock::now();
    if (auto failure = run_chain(chain)) {
      std::cerr << "port_bench: (b) failed: " << *failure << "\n";
      return 1;
    }
    const double b = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (round >= warmup) a_ms.push_back(a), b_ms.push_back(b);
  }
  for (const auto& f : chain) {
    if (fs::file_size(f.glsl) == 0) {
      std::cerr << "port_bench: (b) wrote an empty " << f.glsl << "\n";
      return 1;
    }
  }
  fs::remove_all(tmp);
  const double a = median(a_ms), b = median(b_ms);
  const auto [amin, amax] = std::minmax_element(a_ms.begin(), a_ms.end());
  const auto [bmin, bmax] = std::minmax_element(b_ms.begin(), b_ms.end());
  std::cout << fmt::format("\n  ms per sample ({} ports)   median       min       max\n", ports)
            << fmt::format("  (a) in process          {:>9.1f} {:>9.1f} {:>9.1f}\n", a, *amin,
                           *amax)
            << fmt::format("  (b) chain of processes  {:>9.1f} {:>9.1f} {:>9.1f}\n", b, *bmin,
                           *bmax)
            << fmt::format("  per shader port (median) {:.2f} ms (a), {:.2f} ms (b)\n",
                           a / static_cast<double>(ports), b / static_cast<double>(ports))
            << fmt::format("in-process speed-up: {:.1f}x\n", b / a);
  return b / a >= 5.0 ? 0 : 1;
}
