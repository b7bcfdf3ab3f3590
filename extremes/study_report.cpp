// The study as Markdown with images: a table of every case, then per case its reason, the
// reference's stability, the robust change with its error before and after, and per backend
// what it drew, what the reference computed and a heatmap of the difference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "extremes/study.h"
#include "report/atomic_file.h"
#include "report/png.h"
#include "report/render.h"

namespace shadecheck::extremes {

namespace {

// White is the worst finite error, so the structure shows whatever its size.
double heatmap_scale(const std::vector<float>& error) {
  double scale = 0.0;
  for (float e : error) {
    if (std::isfinite(e)) scale = std::max(scale, static_cast<double>(e));
  }
  return scale > 0 ? scale : 1e-9;
}

// Where the backend's output is not finite, in any channel: NaN cyan, +infinity yellow, -infinity
// blue; every other pixel as the canvas shows it at a quarter of its brightness. to_display
// clamps infinity into range, where it would pass for a bright colour.
Rgba8Image nonfinite_image(const std::vector<float>& rgba, int width, int height) {
  Rgba8Image img = to_display(rgba, width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x)) *
                            4;
      const std::size_t o =
          (static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x)) *
          4;
      bool nan = false, plus = false, minus = false;
      for (std::size_t c = 0; c < 4; ++c) {
        nan = nan || std::isnan(rgba[i + c]);
        plus = plus || rgba[i + c] == std::numeric_limits<float>::infinity();
        minus = minus || rgba[i + c] == -std::numeric_limits<float>::infinity();
      }
      std::array<std::uint8_t, 3> colour{static_cast<std::uint8_t>(img.pixels[o] / 4),
                                         static_cast<std::uint8_t>(img.pixels[o + 1] / 4),
                                         static_cast<std::uint8_t>(img.pixels[o + 2] / 4)};
      if (nan)
        colour = {0, 255, 255};
      else if (plus)
        colour = {255, 255, 0};
      else if (minus)
        colour = {0, 0, 255};
      for (std::size_t c = 0; c < 3; ++c) img.pixels[o + c] = colour[c];
    }
  }
  return img;
}

bool has_nonfinite(const BackendOutcome& b) { return b.census.nan + b.census.inf > 0; }

void write_images(const ProgramResult& p, const std::filesystem::path& dir, Diagnostics& diags) {
  for (const auto& b : p.backends) {
    const auto& run = b.run;
    if (!b.ran || run.backend_rgba.empty()) continue;
    const auto stem = image_stem(p.label, b.backend);
    write_png(dir / (stem + ".backend.png"), to_display(run.backend_rgba, run.width, run.height),
              diags);
    write_png(dir / (stem + ".reference.png"),
              to_display(run.reference_rgba, run.width, run.height), diags);
    write_png(dir / (stem + ".error.png"),
              heatmap(run.error, run.width, run.height, heatmap_scale(run.error)), diags);
    if (has_nonfinite(b))
      write_png(dir / (stem + ".nonfinite.png"),
                nonfinite_image(run.backend_rgba, run.width, run.height), diags);
  }
}

std::string cell(const BackendOutcome* b) {
  if (!b) return "";
  if (!b->ran) return "did not run";
  return fmt::format("{} ({:.2g}; NaN {})", to_string(b->verdict), b->census.max_error,
                     b->census.nan);
}

const BackendOutcome* find(const ProgramResult& p, runner::BackendKind kind) {
  for (const auto& b : p.backends) {
    if (b.backend == kind) return &b;
  }
  return nullptr;
}

void program_section(std::ostringstream& md, const ProgramResult& p) {
  for (const auto& b : p.backends) {
    if (!b.ran) {
      md << fmt::format("- {}: did not run ({})\n", runner::to_string(b.backend), b.why_not);
      continue;
    }
    const auto stem = image_stem(p.label, b.backend);
    md << fmt::format(
        "\n**{}** ({}), `{}`: backend | reference | error (black 0, white {:.3g}; cyan NaN, "
        "magenta "
        "coverage)\n\n",
        runner::to_string(b.backend), to_string(b.verdict), p.label, heatmap_scale(b.run.error));
    md << fmt::format("![]({0}.backend.png) ![]({0}.reference.png) ![]({0}.error.png)\n", stem);
    if (has_nonfinite(b)) {
      md << fmt::format(
          "\nNot finite in the backend's output: NaN at {} pixels (cyan), infinity at {} (yellow "
          "+inf, "
          "blue -inf); the rest dimmed.\n\n![]({}.nonfinite.png)\n",
          b.census.nan, b.census.inf, stem);
    }
  }
}

std::string markdown(const StudyResult& result) {
  std::ostringstream md;
  md << "# Numerical stability at the extremes\n\n";
  for (const auto& info : result.runs_on) {
    md << fmt::format("- **{}**: {} — {}\n", runner::to_string(info.kind), info.renderer,
                      info.version);
  }
  md << fmt::format(
      "\n{} cases in {:.1f} s. Verdicts: conforms (within the derived bound wherever the result is "
      "defined), undefined (differs only where the spec leaves the result undefined), finding "
      "(differs "
      "beyond the derived bound, or did not run), reference-unstable (the double reference "
      "disagrees "
      "with itself). Errors in parentheses are max |backend - exact|.\n\n",
      result.cases.size(), result.wall_seconds);
  md << "| case | covers | verdict | llvmpipe | softpipe | robust variant "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& c : result.cases) {
    md << fmt::format("| [{0}](#{0}) | {1} | **{2}** | {3} | {4} | {5} |\n", c.spec.name,
                      c.spec.covers, to_string(c.verdict),
                      cell(find(c.original, runner::BackendKind::Llvmpipe)),
                      cell(find(c.original, runner::BackendKind::Softpipe)),
                      c.robust_verdict ? std::string(to_string(*c.robust_verdict))
                                       : std::string(c.robust ? "did not run" : ""));
  }
  for (const auto& c : result.cases) {
    md << fmt::format("\n## {}\n\n{} — **{}**. {}\n", c.spec.name, c.spec.covers,
                      to_string(c.verdict), c.reason);
    const auto& r = c.original.reference;
    md << fmt::format(
        "\nReference: unstable at {} of {} pixels; fp32 drifts up to {:.3g} from the stable "
        "reference "
        "(double, cofactor normal matrix), fp16 up to {:.3g}.\n",
        r.unstable, r.compared, r.fp32_drift.max_abs_error, r.fp16_drift.max_abs_error);
    if (!c.robust_summary.empty()) md << "\n" << c.robust_summary << "\n";
    program_section(md, c.original);
    if (c.robust) program_section(md, *c.robust);
  }
  return md.str();
}

}  // namespace

// "normal_zero (robust)" -> "normal_zero_robust": a file-name stem.
std::string image_stem(const std::string& label, runner::BackendKind backend) {
  std::string s;
  for (char ch : label) {
    if (ch == ' ')
      s += '_';
    else if (ch != '(' && ch != ')')
      s += ch;
  }
  return s + "." + std::string(runner::to_string(backend));
}

bool write_study_report(const StudyResult& result, const std::filesystem::path& dir,
                        Diagnostics& diags, const PageContext& context) {
  const int before = diags.count(Severity::Error);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    diags.error(dir.string(), 0, 0, "output",
                fmt::format("cannot create the report directory: {}", ec.message()));
    return false;
  }
  for (const auto& c : result.cases) {
    write_images(c.original, dir, diags);
    if (c.robust) write_images(*c.robust, dir, diags);
  }
  write_file_atomically(dir / "results.json", dump_json(study_json(result), 2) + "\n", diags);
  write_study_html(result, dir, context, diags);
  write_file_atomically(dir / "index.md", markdown(result), diags);  // last: it points at the rest
  return diags.count(Severity::Error) == before;
}

}  // namespace shadecheck::extremes
