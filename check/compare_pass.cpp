// The one-pass comparison: the reference's answers for a row, consumed while they are in cache,
// rows shared among threads, runs of pixels taken eight at a time (judge_batch.inc). Same figures
// as compare_frame() over whole images (compare.cpp).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

#include "check/compare.h"
#include "check/error_stats.h"

namespace shadecheck::check {

namespace {

using detail::Detail;
using detail::Judging;
using detail::StatsBuilder;
using fastpath::Batch;
using fastpath::BatchBits;
using fastpath::BatchFloat;
using fastpath::BatchInts;
using fastpath::Floats16;
using fastpath::kBatch;
using reference::RowAnswers;

// Rows go to threads in blocks of this many, each thread taking the next block not yet taken:
// the drawn part of a frame is a band in the middle, which halves would split unevenly, and a
// thread that wakes late (a millisecond, on a virtual machine whose other core was idle) finds
// the blocks left, not half of the frame waiting for it. The blocks, and the batches, are the
// order the means' sums are formed in, which the plain path follows (compare.h).
constexpr int kRowsPerBlock = kSumBlockRows;
static_assert(static_cast<std::size_t>(kBatch) == kSumLanes);

}  // namespace

namespace detail {

// A block's sums per channel: of the errors against the exact answer, against the model, and of
// the model against the exact answer; of the signed errors and of the bounds. They are added in
// block order at the end, so the means do not depend on which thread took which block.
struct BlockSums {
  std::array<double, 4> vs_exact{}, vs_model{}, model_exact{}, signed_error{}, bound{};
};

// One thread's part of the figures. Indices are positions in scan order (rows from the bottom,
// then x, then channel), so that merged ties go where a single sequential scan would put them.
struct PassTallies {
  std::size_t compared = 0, mismatches = 0;
  std::size_t batched = 0;  // values judged in batches, not yet in the builders' counts
  std::array<double, 4> signed_sum{}, bound_sum{};
  Batch signed_lanes[4]{}, max_bound_lanes[4]{},
      bound_lanes[4]{};  // the batches' parts, folded in by run()
  double worst_ratio = -1.0;
  std::size_t worst_index = std::numeric_limits<std::size_t>::max();
  WorstPixel worst;
  glm::dvec4 max_bound{0.0};
  double largest_bound = -1.0;
  std::size_t largest_index = std::numeric_limits<std::size_t>::max();
  glm::ivec2 largest_pixel{-1, -1};
};

struct PassShare : PassTallies {
  // All three judged against the bounds, the first in full detail: judge_pixel() calls add_as<>
  // with the same arguments.
  StatsBuilder vs_exact{Detail::Full}, vs_model{Detail::Summary}, model_exact{Detail::Summary};
  std::vector<std::size_t>
      beyond;  // pixels beyond their bound (few, or none, in a frame that passes)
  std::vector<std::size_t> mismatched;  // pixels covered in one image only (as few)
  RowAnswers row;
  std::vector<std::uint8_t> state;  // judge_row's, per pixel of the row

  // Ready for another pass; the buffers keep their memory.
  void reset() {
    static_cast<PassTallies&>(*this) = PassTallies{};
    for (StatsBuilder* b : {&vs_exact, &vs_model, &model_exact}) b->clear();
    beyond.clear();
    mismatched.clear();
  }
};

}  // namespace detail

namespace {

using detail::BlockSums;
using detail::PassShare;

// Where one row's figures go: the frame's row and the report's images' rows.
struct RowPointers {
  const float* backend;
  glm::dvec4* bound;  // each may be null: that image is not wanted
  float* rgba;
  float* error;
  float* model;
};

void update_worst(PassShare& s, double observed, double exact, double bound, int x, int y, int c,
                  std::size_t index) {
  const double err = std::fabs(observed - exact);
  const double scale = std::max(bound, 1e-30);
  // Most pixels are far from the worst so far: err < worst * scale / 2 (a margin far beyond
  // the rounding of the product) means err / scale < worst, so the division cannot win.
  if (2.0 * err < s.worst_ratio * scale) return;
  const double ratio = std::isnan(err) ? std::numeric_limits<double>::infinity() : err / scale;
  if (ratio > s.worst_ratio) {
    s.worst_ratio = ratio;
    s.worst_index = index * 4 + static_cast<std::size_t>(c);
    s.worst = {x, y, c, observed, exact, bound};
  }
}

void update_largest(PassShare& s, double largest, int x, int y, std::size_t index) {
  if (largest > s.largest_bound) {
    s.largest_bound = largest;
    s.largest_index = index;
    s.largest_pixel = glm::ivec2(x, y);
  }
}

// One pixel the reference covers and the backend drew.
void judge_pixel(PassShare& s, const RowAnswers& a, std::size_t x, const float* backend, int y,
                 std::size_t index) {
  ++s.compared;
  for (int c = 0; c < 4; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double observed = backend[c];
    const double exact = a.exact(i)[x], bound = a.bound(i)[x], modeled = a.modeled(i)[x];
    s.vs_exact.add_as<Detail::Full, Judging::AgainstBounds>(c, observed, exact, bound);
    s.vs_model.add_as<Detail::Summary, Judging::AgainstBounds>(c, observed, modeled, bound);
    s.model_exact.add_as<Detail::Summary, Judging::AgainstBounds>(c, modeled, exact, bound);
    s.signed_sum[i] += observed - exact;
    s.bound_sum[i] += bound;
    update_worst(s, observed, exact, bound, static_cast<int>(x), y, c, index);
  }
  if (s.vs_exact.end_value()) s.beyond.push_back(index);
  s.vs_model.end_value();
  s.model_exact.end_value();
}

void set_pixel(float* rgba, float r, float g, float b, float a) {
  rgba[0] = r;
  rgba[1] = g;
  rgba[2] = b;
  rgba[3] = a;
}

// Any pixel, one at a time: the reference's coverage against the backend's.
void judge_one(PassShare& s, const RowAnswers& a, std::size_t x, int y, std::size_t index,
               const RowPointers& row, const glm::vec4& clear) {
  const float* backend = row.backend + 4 * x;
  const bool drawn = backend[3] != kCoverageSentinelAlpha;
  if (!a.covered()[x]) {
    if (row.bound) row.bound[x] = glm::dvec4(0.0);
    if (row.rgba) set_pixel(row.rgba + 4 * x, clear.r, clear.g, clear.b, clear.a);
    if (row.model) set_pixel(row.model + 4 * x, clear.r, clear.g, clear.b, clear.a);
    float error = 0.0F;
    if (drawn) {
      ++s.mismatches;
      s.mismatched.push_back(index);
      error = std::numeric_limits<float>::infinity();  // the heatmap's coverage colour
    }
    if (row.error) row.error[x] = error;
    return;
  }
  const glm::dvec4 bound(a.bound(0)[x], a.bound(1)[x], a.bound(2)[x], a.bound(3)[x]);
  if (row.bound) row.bound[x] = bound;
  if (row.rgba)
    set_pixel(row.rgba + 4 * x, static_cast<float>(a.exact(0)[x]),
              static_cast<float>(a.exact(1)[x]), static_cast<float>(a.exact(2)[x]),
              static_cast<float>(a.exact(3)[x]));
  if (row.model)
    set_pixel(row.model + 4 * x, static_cast<float>(a.modeled(0)[x]),
              static_cast<float>(a.modeled(1)[x]), static_cast<float>(a.modeled(2)[x]),
              static_cast<float>(a.modeled(3)[x]));
  // The bounds' figures cover what the reference draws, as tolerance() does.
  for (int c = 0; c < 4; ++c)  // glm::max's (m < b) ? b : m, without its calls
    s.max_bound[c] = s.max_bound[c] < bound[c] ? bound[c] : s.max_bound[c];
  update_largest(s, std::max({bound.x, bound.y, bound.z, bound.w}), static_cast<int>(x), y, index);
  float error = 0.0F;
  if (!drawn) {
    ++s.mismatches;
    s.mismatched.push_back(index);
    error = std::numeric_limits<float>::infinity();
  } else {
    judge_pixel(s, a, x, backend, y, index);
    for (std::size_t c = 0; c < 3; ++c)
      error = std::max(error, static_cast<float>(std::fabs(backend[c] - a.exact(c)[x])));
  }
  if (row.error) row.error[x] = error;
}

// The batched pass (fastpath/batch.h).
#define SHADECHECK_BATCH_KERNEL "check/judge_batch.inc"
#include "fastpath/batch_kernel.inc"

using batched::judge_row;

// Moves the sums `share` gathered over one block into `out`.
void take_sums(PassShare& share, BlockSums& out) {
  for (std::size_t c = 0; c < 4; ++c) {
    out.vs_exact[c] = share.vs_exact.take_sum(c);
    out.vs_model[c] = share.vs_model.take_sum(c);
    out.model_exact[c] = share.model_exact.take_sum(c);
    double signed_sum = share.signed_sum[c];
    for (int i = 0; i < kBatch; ++i) signed_sum += share.signed_lanes[c][i];
    out.signed_error[c] = signed_sum;
    share.signed_sum[c] = 0.0;
    share.signed_lanes[c] = Batch{};
    double bound_sum = share.bound_sum[c];
    for (int i = 0; i < kBatch; ++i) bound_sum += share.bound_lanes[c][i];
    out.bound[c] = bound_sum;
    share.bound_sum[c] = 0.0;
    share.bound_lanes[c] = Batch{};
  }
}

struct Pass {
  const runner::FrameResult& frame;
  reference::FrameReference& reference;
  const FrameImages& images;
  std::atomic<int>& next_block;
  std::vector<BlockSums>& sums;  // one per block

  void run(PassShare& share) const {
    const int width = reference.width(), height = reference.height();
    const auto w = static_cast<std::size_t>(width);
    // Where nothing is drawn: the clear colour, a zero bound, no error (glClear is exact).
    const glm::vec4 clear(reference.clear_color());
    for (int block = next_block.fetch_add(1, std::memory_order_relaxed);
         block * kRowsPerBlock < height;
         block = next_block.fetch_add(1, std::memory_order_relaxed)) {
      const int last = std::min(height, (block + 1) * kRowsPerBlock);
      reference.cover_rows(block * kRowsPerBlock, last);
      for (int y = block * kRowsPerBlock; y < last; ++y) {
        reference.row(y, share.row);
        const std::size_t first = static_cast<std::size_t>(y) * w;
        const RowPointers row{
            frame.rgba.data() + first * 4,
            images.bounds ? images.bounds->bound.data() + first : nullptr,
            images.reference_rgba ? images.reference_rgba->data() + first * 4 : nullptr,
            images.error ? images.error->data() + first : nullptr,
            images.model_rgba ? images.model_rgba->data() + first * 4 : nullptr};
        judge_row(share, share.row, y, first, row, clear);
      }
      take_sums(share, sums[static_cast<std::size_t>(block)]);
    }
    // The batches' lanes and counts into the figures (their sums are the blocks').
    for (StatsBuilder* b : {&share.vs_exact, &share.vs_model, &share.model_exact}) {
      b->flush_lanes();
      b->count_values(share.batched, 0, 0);
    }
    share.batched = 0;
    for (std::size_t c = 0; c < 4; ++c)
      for (int i = 0; i < kBatch; ++i) {
        const double b = share.max_bound_lanes[c][i];
        share.max_bound[static_cast<int>(c)] =
            share.max_bound[static_cast<int>(c)] < b ? b : share.max_bound[static_cast<int>(c)];
      }
  }
};

void merge(PassShare& into, const PassShare& from) {
  into.vs_exact.merge(from.vs_exact);
  into.vs_model.merge(from.vs_model);
  into.model_exact.merge(from.model_exact);
  into.compared += from.compared;
  into.mismatches += from.mismatches;
  for (std::size_t c = 0; c < 4; ++c) into.signed_sum[c] += from.signed_sum[c];
  if (from.worst_ratio > into.worst_ratio ||
      (from.worst_ratio == into.worst_ratio && from.worst_index < into.worst_index)) {
    into.worst_ratio = from.worst_ratio;
    into.worst_index = from.worst_index;
    into.worst = from.worst;
  }
  into.beyond.insert(into.beyond.end(), from.beyond.begin(), from.beyond.end());
  into.mismatched.insert(into.mismatched.end(), from.mismatched.begin(), from.mismatched.end());
  into.max_bound = glm::max(into.max_bound, from.max_bound);
  if (from.largest_bound > into.largest_bound ||
      (from.largest_bound == into.largest_bound && from.largest_index < into.largest_index)) {
    into.largest_bound = from.largest_bound;
    into.largest_index = from.largest_index;
    into.largest_pixel = from.largest_pixel;
  }
}

}  // namespace

PixelPass::PixelPass(unsigned threads) : team_(threads) {}
PixelPass::~PixelPass() = default;

Comparison compare_pixels(const runner::FrameResult& frame, reference::FrameReference& reference,
                          const FrameImages& images, unsigned threads) {
  PixelPass pass(threads);
  return pass.run(frame, reference, images);
}

Comparison PixelPass::run(const runner::FrameResult& frame, reference::FrameReference& reference,
                          const FrameImages& images) {
  Comparison out;
  if (images.beyond) images.beyond->clear();
  if (images.mismatched) images.mismatched->clear();
  const std::size_t pixels =
      static_cast<std::size_t>(reference.width()) * static_cast<std::size_t>(reference.height());
  if (frame.width != reference.width() || frame.height != reference.height() ||
      frame.rgba.size() < pixels * 4) {
    out.coverage_mismatches = pixels;  // a frame of another size matches nothing
    return out;
  }
  if (images.bounds) {
    images.bounds->width = reference.width();
    images.bounds->height = reference.height();
    images.bounds->rows = reference::RowOrder::BottomUp;
    images.bounds->bound.resize(pixels);  // every entry is written by the pass
  }
  if (images.reference_rgba) images.reference_rgba->resize(pixels * 4);
  if (images.error) images.error->resize(pixels);
  if (images.model_rgba) images.model_rgba->resize(pixels * 4);

  const unsigned threads = team_.size();
  while (shares_.size() < threads) shares_.push_back(std::make_unique<PassShare>());
  for (unsigned t = 0; t < threads; ++t) shares_[t]->reset();
  const auto blocks =
      static_cast<std::size_t>((reference.height() + kRowsPerBlock - 1) / kRowsPerBlock);
  block_sums_.assign(blocks, detail::BlockSums{});
  next_block_.store(0, std::memory_order_relaxed);
  const Pass pass{frame, reference, images, next_block_, block_sums_};
  team_.run(threads, [&](unsigned t) { pass.run(*shares_[t]); });
  for (unsigned t = 1; t < threads; ++t) merge(*shares_[0], *shares_[t]);
  PassShare& s = *shares_[0];
  for (const detail::BlockSums& block : block_sums_)  // in block order: see BlockSums
    for (std::size_t c = 0; c < 4; ++c) {
      s.vs_exact.add_sum(c, block.vs_exact[c]);
      s.vs_model.add_sum(c, block.vs_model[c]);
      s.model_exact.add_sum(c, block.model_exact[c]);
      s.signed_sum[c] += block.signed_error[c];
      s.bound_sum[c] += block.bound[c];
    }

  out.pixels_compared = s.compared;
  out.coverage_mismatches = s.mismatches;
  out.pixels = s.vs_exact.finish();
  out.pixels_vs_model = s.vs_model.finish();
  out.model_vs_exact = s.model_exact.finish();
  out.worst = s.worst;
  for (std::size_t c = 0; c < 4; ++c) {
    out.mean_signed[c] = s.compared ? s.signed_sum[c] / static_cast<double>(s.compared) : 0.0;
    out.max_bound[c] = s.max_bound[static_cast<int>(c)];
    out.mean_bound[c] = s.compared ? s.bound_sum[c] / static_cast<double>(s.compared) : 0.0;
  }
  if (images.bounds) {
    images.bounds->max_bound = s.max_bound;
    images.bounds->worst_pixel = s.largest_pixel;
  }
  if (images.beyond) {  // the threads took rows in blocks: back into scan order
    *images.beyond = s.beyond;
    std::sort(images.beyond->begin(), images.beyond->end());
  }
  if (images.mismatched) {
    *images.mismatched = s.mismatched;
    std::sort(images.mismatched->begin(), images.mismatched->end());
  }
  return out;
}

}  // namespace shadecheck::check
