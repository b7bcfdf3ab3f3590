// The extremes study: every case of the catalogue on each backend and on the reference, with one
// verdict per case (docs/extremes.md says how each is reached).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/conformance.h"
#include "extremes/catalogue.h"
#include "report/diagnostic.h"
#include "report/html_page.h"
#include "runner/backend.h"

namespace shadecheck::extremes {

enum class Verdict {
  Conforms,   // within the derived bound wherever the spec defines the result
  Undefined,  // differs (or has no value) only where the spec leaves the result undefined
  Finding,    // differs beyond the derived bound where the result is defined, or did not run
  ReferenceUnstable,  // the double reference disagrees with itself under an equivalent formulation
};
std::string_view to_string(
    Verdict verdict);  // "conforms", "undefined", "finding", "reference-unstable"

// Half an 8-bit step: a difference a canvas could show.
inline constexpr double kVisibleDifference = 0.5 / 255.0;
// A bound at least this wide in a colour channel constrains nothing (colours span 0..1).
inline constexpr double kVacuousBound = 1.0;
// The depth resolution the spec guarantees: OpenGL ES 2.0 requires a depth buffer of at least 16
// bits, so fragments this close to each other, or to the clear value 1.0 or the near plane's 0,
// may be ordered either way.
inline constexpr double kSpecDepthResolution = 0x1p-16;
// Two evaluations in double of equivalent formulations agree far closer than this where the
// reference is stable (their own rounding is near 1e-15).
inline constexpr double kReferenceAgreement = 1e-6;

// Every covered pixel of one backend's frame, sorted by what the spec says about it. A pixel is
// "defined" when the exact result is finite, its derived bound is finite and narrower than the
// colour range, it is no depth near-tie and the reference is stable there; the others are
// undefined for the reason counted.
struct PixelCensus {
  std::size_t compared = 0;             // covered in both images
  std::size_t coverage_mismatches = 0;  // covered in exactly one, unexplained
  std::size_t defined = 0;
  std::size_t beyond_bound = 0;   // defined pixels beyond their bound (or not finite)
  std::size_t no_value = 0;       // the exact result is NaN or infinite
  std::size_t vacuous_bound = 0;  // the bound is infinite or wider than the colour range
  std::size_t depth_tie =
      0;                     // depth within kSpecDepthResolution of another fragment's or of 0 or 1
  std::size_t unstable = 0;  // the reference is unstable there
  std::size_t undefined_differing = 0;  // undefined pixels where backend and exact differ visibly
  std::size_t no_value_backend_finite = 0;  // of no_value, pixels the backend gave a finite colour
  std::size_t nan = 0, inf = 0;             // the backend's output (pixels with any such channel)
  std::size_t above_one = 0, below_zero = 0;  // RGB a canvas would clamp
  double max_error = 0.0;                     // |backend - exact| over pixels where both are finite
  double max_error_defined = 0.0;
  double max_bound_defined = 0.0;
  check::WorstPixel worst;               // the defined pixel furthest beyond its bound
  int mismatch_x = -1, mismatch_y = -1;  // the first coverage mismatch that is no depth tie
  bool mismatch_backend_covered = false;
};

// A program's pixels against a stable reference.
struct ErrorFigures {
  std::size_t compared = 0;           // pixels where the stable reference has a finite value
  std::size_t nonfinite = 0;          // of those, pixels left NaN or infinite
  std::size_t no_value = 0;           // pixels where the stable reference itself is not finite
  std::size_t visibly_different = 0;  // of those, finite but more than kVisibleDifference apart
  double max_abs_error = 0.0;         // over the pixels compared and finite
  double mean_abs_error = 0.0;
};

struct BackendOutcome {
  runner::BackendKind backend = runner::BackendKind::Llvmpipe;
  bool ran = false;
  std::string why_not;    // when it did not run: the status and the first error
  check::ProgramRun run;  // judge_frame's figures and images, against the exact reference
  PixelCensus census;
  ErrorFigures vs_stable;
  Verdict verdict = Verdict::Conforms;
};

// The reference against itself: the chapter's formulation in double (E), the cofactor normal
// matrix in double (S, the stable reference) and S in camera-relative coordinates (S').
struct ReferenceStability {
  std::size_t compared = 0;
  std::size_t unstable =
      0;  // pixels where E, S and S' disagree (finiteness, or kReferenceAgreement)
  std::size_t exact_nonfinite = 0;    // pixels where E is NaN or infinite
  std::size_t stable_nonfinite = 0;   // pixels where S is
  double max_form_difference = 0.0;   // |E - S| where both are finite
  double max_frame_difference = 0.0;  // |S - S'| where both are finite
  ErrorFigures fp32_drift;            // S evaluated in fp32 (both stages) against S
  ErrorFigures fp16_drift;  // S with an fp16 fragment stage (llvmpipe's mediump) against S
  int width = 0, height = 0;
  std::vector<unsigned char> unstable_mask;  // row 0 at the bottom
};

// One scene as run: a case, or its robust variant.
struct ProgramResult {
  std::string label;  // "normal_zero", "normal_zero (robust)"
  std::string scene_file;
  bool prepared = false;
  std::string why_not;  // when it could not be prepared
  std::string declared_fragment_precision;
  std::vector<BackendOutcome> backends;
  ReferenceStability reference;
  Diagnostics diagnostics;
};

struct CaseResult {
  Case spec;
  ProgramResult original;
  std::optional<ProgramResult> robust;
  Verdict verdict = Verdict::Conforms;
  std::string reason;
  std::optional<Verdict> robust_verdict;
  std::string robust_summary;  // the robust change with its error before and after
};

struct StudyOptions {
  std::vector<runner::BackendKind> backends{runner::BackendKind::Llvmpipe,
                                            runner::BackendKind::Softpipe};
  double timeout_seconds =
      0.0;  // per draw; 0 scales it with the work (check::default_draw_timeout)
  // Programs a child draws in turn (one context, one canary run): the catalogue's cases are
  // hostile only to numbers, and a fault still costs just the request it hit.
  std::size_t requests_per_child = 16;
};

struct StudyResult {
  std::vector<CaseResult> cases;
  std::vector<runner::BackendInfo> runs_on;  // one per backend that started
  Diagnostics diagnostics;                   // the catalogue's, and scenes that could not be read
  bool input_error = false;                  // the catalogue could not be read at all
  double wall_seconds = 0.0;
};

StudyResult run_study(const Catalogue& catalogue, const StudyOptions& options);

// Verdicts (verdict.cpp): one backend's, and the case's from all of them with the reference.
Verdict backend_verdict(const BackendOutcome& outcome);
void judge_case(CaseResult& result);

// {"cases": [...], "summary": {...}, "runs_on": [...], "diagnostics": [...]} (docs/extremes.md).
nlohmann::json study_json(const StudyResult& result);
// index.md and, per case and backend, the backend's image, the reference's and a heatmap (NaN
// cyan, coverage mismatches magenta), into dir: the CLI passes the staging folder of
// write_output_dir (report/output_dir.h), which swaps the whole report in at once.
bool write_study_report(const StudyResult& result, const std::filesystem::path& dir,
                        Diagnostics& diags, const PageContext& context = {});
// index.html: the table of cases and each case's runs with the pixel inspector (docs/report.md).
void write_study_html(const StudyResult& result, const std::filesystem::path& dir,
                      const PageContext& context, Diagnostics& diags);
// The stem of a run's image files: "normal_zero (robust)" on llvmpipe is
// "normal_zero_robust.llvmpipe".
std::string image_stem(const std::string& label, runner::BackendKind backend);

}  // namespace shadecheck::extremes
