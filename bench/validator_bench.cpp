// validator_bench: how much does checking the chapter's shaders in process save over running
// glslangValidator once per shader?
//
//  (a) in process: for each shader, load_source + lint_shader (webgl1) + compile_to_spirv
//      (glslang, spirv-val, spirv-opt -O, spirv-val again). All shaders are one sample.
//  (b) out of process: one `glslangValidator -S vert|frag FILE` per shader, output to /dev/null,
//      waited for. All shaders are one sample. This does strictly less work than (a).
//
// The two are interleaved (a, b, a, b, ...) after warm-up rounds so that drift in the machine's
// load hits both alike. Exit 0, or 1 when a shader fails either way (the message says which),
// or 2 on a usage error.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "report/render.h"
#include "validator/linter.h"
#include "validator/source.h"
#include "validator/spirv.h"

namespace {

namespace fs = std::filesystem;
namespace sv = shadecheck::validator;
using Clock = std::chrono::steady_clock;

#ifdef SHADECHECK_GLSLANG_VALIDATOR
constexpr const char* kDefaultGlslang = SHADECHECK_GLSLANG_VALIDATOR;
#else
constexpr const char* kDefaultGlslang = "glslangValidator";  // looked up on PATH
#endif

struct Options {
  fs::path shaders_dir = fs::path(SHADECHECK_SOURCE_DIR) / "shaders";
  int rounds = 15;
  int warmup = 2;
  std::string glslang = kDefaultGlslang;
};

struct Shader {
  std::string path;
  std::string stage;  // "vert" or "frag", for glslangValidator -S
};

void usage(std::ostream& out) {
  out << "usage: validator_bench [SHADERS_DIR] [--rounds N] [--warmup N] [--glslang PATH]\n"
         "  SHADERS_DIR  directory whose *.vert and *.frag are measured (default: "
      << (fs::path(SHADECHECK_SOURCE_DIR) / "shaders").string()
      << ")\n"
         "  --rounds N   measured rounds of each method (default 15)\n"
         "  --warmup N   unmeasured rounds first (default 2)\n"
         "  --glslang P  glslangValidator to run for (b) (default: "
      << kDefaultGlslang << ")\n";
}

std::optional<int> parse_count(std::string_view text, int minimum) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || value < minimum) return std::nullopt;
  return value;
}

// Returns nullopt after printing why when the arguments are unusable.
std::optional<Options> parse_args(int argc, char** argv) {
  Options options;
  bool have_dir = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> std::optional<std::string_view> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string_view(argv[++i]);
    };
    if (arg == "-h" || arg == "--help") {
      usage(std::cout);
      std::exit(0);
    } else if (arg == "--rounds" || arg == "--warmup") {
      const auto text = value();
      const auto n = text ? parse_count(*text, arg == "--rounds" ? 1 : 0) : std::nullopt;
      if (!n) {
        std::cerr << "validator_bench: " << arg << " needs a whole number"
                  << (arg == "--rounds" ? " >= 1" : " >= 0") << "\n";
        return std::nullopt;
      }
      (arg == "--rounds" ? options.rounds : options.warmup) = *n;
    } else if (arg == "--glslang") {
      const auto text = value();
      if (!text) {
        std::cerr << "validator_bench: --glslang needs a path\n";
        return std::nullopt;
      }
      options.glslang = std::string(*text);
    } else if (!arg.starts_with("-") && !have_dir) {
      options.shaders_dir = arg;
      have_dir = true;
    } else {
      std::cerr << "validator_bench: unexpected argument '" << arg << "'\n";
      usage(std::cerr);
      return std::nullopt;
    }
  }
  return options;
}

std::vector<Shader> find_shaders(const fs::path& dir) {
  std::vector<Shader> shaders;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".vert" || ext == ".frag")) {
      shaders.push_back({entry.path().string(), ext.string().substr(1)});
    }
  }
  std::sort(shaders.begin(), shaders.end(),
            [](const Shader& a, const Shader& b) { return a.path < b.path; });
  return shaders;
}

std::string first_error(const shadecheck::Diagnostics& diags) {
  for (const auto& d : diags.items()) {
    if (d.severity == shadecheck::Severity::Error) return shadecheck::format_diagnostic(d);
  }
  return "failed without a diagnostic";
}

// (a): the in-process pipeline. Returns the first shader that failed, with why.
std::optional<std::string> run_in_process(const std::vector<Shader>& shaders) {
  const sv::LintOptions lint_options;    // webgl1
  const sv::SpirvOptions spirv_options;  // -O
  for (const auto& shader : shaders) {
    shadecheck::Diagnostics diags;
    const auto source = sv::load_source(shader.path, std::nullopt, diags);
    if (!source) return "load: " + first_error(diags);
    const auto lint = sv::lint_shader(*source, lint_options);
    if (lint.diagnostics.has_errors()) return "lint: " + first_error(lint.diagnostics);
    if (!sv::compile_to_spirv(*source, spirv_options, diags))
      return "compile: " + first_error(diags);
  }
  return std::nullopt;
}

// One glslangValidator process, stdout and stderr to /dev/null; its exit status, or -1 when it
// could not be started (errno in `spawn_error`).
int run_glslang(const std::string& glslang, const Shader& shader, int& spawn_error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string a0 = glslang, a1 = "-S", a2 = shader.stage, a3 = shader.path;
  char* args[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  pid_t pid = 0;
  const bool search_path = glslang.find('/') == std::string::npos;
  const int rc = search_path ? posix_spawnp(&pid, glslang.c_str(), &actions, nullptr, args, environ)
                             : posix_spawn(&pid, glslang.c_str(), &actions, nullptr, args, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    spawn_error = rc;
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      spawn_error = errno;
      return -1;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// (b): one process per shader.
std::optional<std::string> run_out_of_process(const std::string& glslang,
                                              const std::vector<Shader>& shaders) {
  for (const auto& shader : shaders) {
    int spawn_error = 0;
    const int status = run_glslang(glslang, shader, spawn_error);
    if (status < 0)
      return fmt::format("{}: cannot run {}: {}", shader.path, glslang, std::strerror(spawn_error));
    if (status != 0)
      return fmt::format("{}: {} -S {} exited {}", shader.path, glslang, shader.stage, status);
  }
  return std::nullopt;
}

struct Summary {
  double median = 0, min = 0, max = 0;
};

Summary summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  const double median = n % 2 == 1 ? ms[n / 2] : (ms[n / 2 - 1] + ms[n / 2]) / 2.0;
  return {median, ms.front(), ms.back()};
}

template <typename F>
double time_ms(F&& f, std::optional<std::string>& failure) {
  const auto start = Clock::now();
  failure = f();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = parse_args(argc, argv);
  if (!options) return 2;
  std::error_code ec;
  if (!fs::is_directory(options->shaders_dir, ec)) {
    std::cerr << "validator_bench: " << options->shaders_dir.string() << " is not a directory\n";
    return 2;
  }
  const auto shaders = find_shaders(options->shaders_dir);
  if (shaders.empty()) {
    std::cerr << "validator_bench: no .vert or .frag files in " << options->shaders_dir.string()
              << "\n";
    return 2;
  }

  std::cout
      << fmt::format("validator_bench: {} shaders in {}\n", shaders.size(),
                     options->shaders_dir.string())
      << fmt::format("  {} warm-up rounds, then {} measured rounds, interleaved a, b, a, b, ...\n",
                     options->warmup, options->rounds)
      << "  (a) in process:     load_source + lint_shader (webgl1) + compile_to_spirv\n"
         "                      (glslang, spirv-val, spirv-opt -O, spirv-val again) per shader\n"
      << fmt::format("  (b) out of process: one '{} -S vert|frag FILE' process per shader\n",
                     options->glslang)
      << "  note: (b) does strictly less work than (a): it only validates GLSL ES 1.00 (no WebGL\n"
         "        rules, no SPIR-V: glslang refuses to make SPIR-V from #version 100)\n"
      << std::flush;

  std::vector<double> in_process, out_of_process;
  const int total = options->warmup + options->rounds;
  for (int round = 0; round < total; ++round) {
    std::optional<std::string> failure;
    const double a = time_ms([&] { return run_in_process(shaders); }, failure);
    if (failure) {
      std::cerr << "validator_bench: (a) in process failed: " << *failure << "\n";
      return 1;
    }
    const double b =
        time_ms([&] { return run_out_of_process(options->glslang, shaders); }, failure);
    if (failure) {
      std::cerr << "validator_bench: (b) out of process failed: " << *failure << "\n";
      return 1;
    }
    if (round >= options->warmup) {
      in_process.push_back(a);
      out_of_process.push_back(b);
    }
  }

  const Summary a = summarize(in_process);
  const Summary b = summarize(out_of_process);
  std::cout << fmt::format("\n  ms per sample ({} shaders)   median       min       max\n",
                           shaders.size())
            << fmt::format("  (a) in process            {:>9.2f} {:>9.2f} {:>9.2f}\n", a.median,
                           a.min, a.max)
            << fmt::format("  (b) out of process        {:>9.2f} {:>9.2f} {:>9.2f}\n", b.median,
                           b.min, b.max)
            << fmt::format("  per shader (median)       {:>9.3f} ms (a), {:.3f} ms (b)\n",
                           a.median / static_cast<double>(shaders.size()),
                           b.median / static_cast<double>(shaders.size()))
            << fmt::format("in-process speed-up: {:.1f}x\n", b.median / a.median);
  return 0;
}
