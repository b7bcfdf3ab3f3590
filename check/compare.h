// The verifier: plain float buffers in, figures and a verdict out. It never touches GL, and it
// reads the reference only through its images (amber's Verifier, in this project's terms).
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "check/vertex_outputs.h"
#include "fastpath/thread_team.h"
#include "reference/evaluate.h"
#include "reference/frame_reference.h"
#include "reference/tolerance.h"
#include "runner/draw_request.h"

namespace shadecheck::check {

// Error figures over a set of values, per channel (RGBA).
struct ErrorStats {
  std::size_t count = 0;
  std::array<double, 4> max_abs{};
  std::array<double, 4> mean_abs{};
  std::array<double, 4> p99_abs{};
  double max_ulp = 0.0;          // |observed - exact| in ULPs of fp32 at the exact value
  double max_8bit_steps = 0.0;   // |observed - exact| * 255
  std::size_t beyond_bound = 0;  // values whose error exceeds the derived bound in any channel
  // Values with a channel whose derived bound is infinite or NaN: the error analysis cannot bound
  // them (a magnitude beyond the precision's range, a divisor its error could make zero), so
  // they are not within tolerance whatever their error; the verdict says "unbounded".
  std::size_t unbounded = 0;
  double max_abs_error() const;  // over the four channels
};

struct WorstPixel {
  int x = -1, y = -1;  // GL window coordinates, y from the bottom
  int channel = 0;
  double observed = 0.0, exact = 0.0, bound = 0.0;
};

struct Comparison {
  std::size_t pixels_compared = 0;      // covered in both images
  std::size_t coverage_mismatches = 0;  // covered in exactly one
  ErrorStats pixels;                    // backend vs exact
  ErrorStats pixels_vs_model;           // backend vs the reference in the backend's precision
  ErrorStats
      model_vs_exact;    // the reference in that precision vs exact: what precision alone costs
  ErrorStats vertices;   // captured vertex outputs vs the reference's
  ErrorStats positions;  // captured gl_Position vs the reference's
  std::size_t vertex_values_compared = 0;
  WorstPixel worst;  // the pixel furthest beyond its bound (or the largest error)
  std::array<double, 4> mean_signed{};  // backend - exact, for telling darker from brighter
  std::array<double, 4> max_bound{};
  // The mean bound over the pixels covered in both images, per channel: how loose the tolerance
  // is where it is applied (infinite or NaN once a compared pixel has no finite bound).
  std::array<double, 4> mean_bound{};
  // Pixels judged against the fragment the backend kept where two faces are closer in depth than
  // its fp32 depth arithmetic can order (reference::PixelHit::rival; GL leaves the choice open).
  std::size_t depth_order_ties = 0;
  // Pixels whose coverage, or winning face, the window positions' derived errors leave open
  // (reference/coverage_band.h), and of those the ones judged against another answer than the
  // reference's own because the backend's value fits that one.
  std::size_t undecided_pixels = 0;
  std::size_t undecided_taken = 0;
};

// The harness clears alpha to this sentinel, so that coverage can be read off the backend's
// image even where a shader draws the clear colour (unlit faces are black on black).
inline constexpr float kCoverageSentinelAlpha = -1.0F;

// The order the means' sums are formed in, by PixelPass and by compare_images() alike, so that
// the two give the same bits: per block of kSumBlockRows rows, each run of pixels covered in both
// images in batches of kSumLanes from its start (compare.cpp says how the sums run).
inline constexpr int kSumBlockRows = 8;
inline constexpr std::size_t kSumLanes = 8;

// `vertex_bounds` (one per mesh vertex) judge the captured vertex outputs; without them those
// are measured but not judged.
Comparison compare_frame(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                         const reference::ReferenceImage& model,
                         const reference::ToleranceImage& bounds, bool per_fragment,
                         const std::vector<reference::VertexTolerance>* vertex_bounds = nullptr);

// What the one-pass comparison leaves behind besides its figures (any may be null): the bound of
// every pixel as reference::tolerance() writes it, the exact image as RGBA floats and the error
// image of error_image(), both row 0 at the bottom, for the report.
struct FrameImages {
  reference::ToleranceImage* bounds = nullptr;
  std::vector<float>* reference_rgba = nullptr;
  std::vector<float>* error = nullptr;
  std::vector<std::size_t>* beyond =
      nullptr;  // the pixels (y * width + x) beyond their bound, ascending
  std::vector<std::size_t>* mismatched =
      nullptr;  // the pixels covered in one image only, ascending
  // The precision model's colour, RGBA as floats (the clear colour where nothing is drawn): the
  // report's pixel inspector shows it beside the exact one.
  std::vector<float>* model_rgba = nullptr;
};

// compare_frame()'s pixels, and what PixelPass::run() leaves in `images` besides (the bound image
// aside, which is `bounds`), from the whole images: the plain path (check/frame_path.h).
Comparison compare_images(const runner::FrameResult& frame, const reference::ReferenceImage& exact,
                          const reference::ReferenceImage& model,
                          const reference::ToleranceImage& bounds, const FrameImages& images);

namespace detail {
struct PassShare;  // compare_pass.cpp: one thread's figures and row buffers
struct BlockSums;  // compare_pass.cpp: one block of rows' sums
}  // namespace detail

// The pixels' figures of compare_frame() above given evaluate()'s exact and modelled images and
// tolerance()'s bounds, from one pass over the rows of `reference` (prepared for this frame), on
// the team's threads; the vertex outputs are compare_vertices()'. The threads take blocks of
// rows as they come free; the sums are kept per block and added in block order, and ties go to
// the first pixel in scan order, so a run's figures do not depend on which thread took which
// block. The means may differ from the sequential sum in the last bits.
//
// A PixelPass keeps its threads and their buffers (rows of answers, histograms) from frame to
// frame, so that a frame costs its arithmetic and not their allocation and first touch.
class PixelPass {
 public:
  explicit PixelPass(unsigned threads = fastpath::ThreadTeam::cores());
  ~PixelPass();
  PixelPass(const PixelPass&) = delete;
  PixelPass& operator=(const PixelPass&) = delete;

  // Covers each block of rows of `reference` just before reading it, where its prepare()
  // deferred that (reference::FrameSetup::defer_coverage).
  Comparison run(const runner::FrameResult& frame, reference::FrameReference& reference,
                 const FrameImages& images);
  // Its threads, for the frame's set-up (reference::FrameSetup::team) between passes.
  fastpath::ThreadTeam& team() { return team_; }

 private:
  fastpath::ThreadTeam team_;
  std::vector<std::unique_ptr<detail::PassShare>> shares_;
  std::atomic<int> next_block_{0};             // the next block of rows a thread takes
  std::vector<detail::BlockSums> block_sums_;  // one per block of rows
};

// One pass on a PixelPass of `threads` made for it.
Comparison compare_pixels(const runner::FrameResult& frame, reference::FrameReference& reference,
                          const FrameImages& images, unsigned threads);

// The captured vertex outputs, found by `names`, against the reference's `exact` ones, judged
// against `bounds` when given (measured only otherwise), into out.vertices and
// out.vertex_values_compared; the captured gl_Position, where `position_bounds` are given, into
// out.positions.
void compare_vertices(const runner::FrameResult& frame,
                      const std::vector<reference::VertexOutput>& exact, bool per_fragment,
                      const std::vector<reference::VertexTolerance>* bounds, Comparison& out,
                      const std::vector<glm::vec4>* position_bounds = nullptr,
                      const VertexOutputNames& names = {});

// A per-pixel error image (max over RGB of |backend - exact|), for the heatmap; row 0 at the
// bottom.
std::vector<float> error_image(const runner::FrameResult& frame,
                               const reference::ReferenceImage& exact);

}  // namespace shadecheck::check
