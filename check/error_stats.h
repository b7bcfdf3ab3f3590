// StatsBuilder: accumulates ErrorStats one value (pixel or vertex) at a time, channel by channel,
// without allocating per value, and merges with another builder (one per thread).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include "check/compare.h"
#include "fastpath/batch.h"

namespace shadecheck::check::detail {

// |observed - exact| in ULPs of fp32 at the exact value: 2^(e - 23) for a normal fp32 exponent
// e, the subnormal spacing 2^-149 below. Powers of two are built from their bits, so the division
// is an exact scaling (what ldexp(1, ilogb(a) - 23) gave, without the library calls).
inline double ulps32(double err, double exact) {
  const double a = std::fabs(exact);
  if (!(a >= 0x1p-126)) return err * 0x1p149;
  if (std::isinf(a)) return err / a;
  const int e = static_cast<int>((std::bit_cast<std::uint64_t>(a) >> 52) & 0x7FF) - 1023;
  return err * std::bit_cast<double>(static_cast<std::uint64_t>(1023 + 23 - e) << 52);
}

// What a builder gathers besides the sums and maxima: Full adds the 99th percentile, the ULPs
// and the 8-bit steps.
enum class Detail { Summary, Full };
// Whether a builder's values are judged against their bounds, or only measured (values that
// have no bounds).
enum class Judging { AgainstBounds, MeasuredOnly };

class StatsBuilder {
 public:
  explicit StatsBuilder(Detail detail, Judging judging = Judging::AgainstBounds)
      : detailed_(detail == Detail::Full), judged_(judging == Judging::AgainstBounds) {
    if (detailed_) histogram_ = std::make_unique<Histogram>();
  }

  void add(int channel, double observed, double exact, double bound) {
    if (detailed_)
      judged_ ? add_as<Detail::Full, Judging::AgainstBounds>(channel, observed, exact, bound)
              : add_as<Detail::Full, Judging::MeasuredOnly>(channel, observed, exact, bound);
    else
      judged_ ? add_as<Detail::Summary, Judging::AgainstBounds>(channel, observed, exact, bound)
              : add_as<Detail::Summary, Judging::MeasuredOnly>(channel, observed, exact, bound);
  }
  // add() for a builder known to be made with this detail and judging (the pass's inner loop:
  // no tests of the two at every channel).
  template <Detail D, Judging J>
  void add_as(int channel, double observed, double exact, double bound) {
    add_into<D, J>(sum_[static_cast<std::size_t>(channel)], channel, observed, exact, bound);
  }
  // add() for a value the pass judges in a batch (check/judge_batch.inc), by code that judges one
  // value at a time: its error is summed in lane `lane`, as the pass sums it, so that the sums
  // are formed in the pass's order (compare_images()).
  void add_in_lane(int channel, double observed, double exact, double bound, std::size_t lane) {
    const auto c = static_cast<std::size_t>(channel);
    double sum = lanes_.sum[c][lane];  // (a vector's lane is no object to refer to)
    if (detailed_)
      judged_ ? add_into<Detail::Full, Judging::AgainstBounds>(sum, channel, observed, exact, bound)
              : add_into<Detail::Full, Judging::MeasuredOnly>(sum, channel, observed, exact, bound);
    else
      judged_
          ? add_into<Detail::Summary, Judging::AgainstBounds>(sum, channel, observed, exact, bound)
          : add_into<Detail::Summary, Judging::MeasuredOnly>(sum, channel, observed, exact, bound);
    lanes_.sum[c][lane] = sum;
  }
  template <Detail D, Judging J>
  void add_into(double& sum, int channel, double observed, double exact, double bound) {
    // A NaN on either side is an infinite error (the difference of two equal infinities stays NaN).
    double err = std::fabs(observed - exact);
    if (std::isnan(err) && (std::isnan(observed) || std::isnan(exact)))
      err = std::numeric_limits<double>::infinity();
    const auto c = static_cast<std::size_t>(channel);
    sum += err;
    ++n_[c];
    stats_.max_abs[c] = std::max(stats_.max_abs[c], err);
    if constexpr (D == Detail::Full) {
      ++(*histogram_)[c][bin_of(err)];
      if (err > 0.0) stats_.max_ulp = std::max(stats_.max_ulp, ulps32(err, exact));
    }
    if constexpr (J == Judging::AgainstBounds) {
      if (!(bound < std::numeric_limits<double>::infinity()))
        unbounded_ = true;  // inf or NaN
      else if (err > bound)
        over_ = true;
    }
  }
  // What the batched pass (check/judge_batch.inc) gathers in lanes until flush_lanes(): per
  // channel the sum and the maximum of the errors, and the largest error in ULPs.
  struct Lanes {
    fastpath::Batch sum[4]{}, max[4]{};  // C arrays: see fastpath/batch.h
    fastpath::Batch max_ulp{};
  };
  Lanes& lanes() { return lanes_; }
  // A channel's histogram row (detailed builders), for the batched pass's counts.
  std::uint32_t* histogram(std::size_t channel) { return (*histogram_)[channel].data(); }
  // Room for one batch's bins of a channel (detailed builders), for the batched pass. They are
  // counted when the room runs out and in flush_lanes(): counted as each batch makes them, every
  // increment would wait for the store of the batch's bins, and for the increment before at the
  // same address.
  std::int32_t* pending_bins(std::size_t channel) {
    if (pending_count_[channel] + fastpath::kBatch > kPending) count_pending(channel);
    return pending_[channel].data() + pending_count_[channel];
  }
  void add_pending(std::size_t channel) { pending_count_[channel] += fastpath::kBatch; }
  // end_value() for `values` values at once, each with all four channels added: `beyond` of
  // them beyond their bound, `unbounded` with a channel that has none.
  void count_values(std::size_t values, std::size_t beyond, std::size_t unbounded) {
    stats_.count += values;
    stats_.beyond_bound += beyond;
    stats_.unbounded += unbounded;
    for (auto& n : n_) n += values;
  }
  // The sum of a channel's errors gathered since the last call (lanes folded in order), then
  // none: the pass sums its blocks of rows apart and adds them in block order (add_sum()), so
  // its means do not depend on which thread judged which block.
  double take_sum(std::size_t c) {
    double total = sum_[c];
    for (int i = 0; i < fastpath::kBatch; ++i) total += lanes_.sum[c][i];
    lanes_.sum[c] = fastpath::Batch{};
    sum_[c] = 0.0;
    return total;
  }
  void add_sum(std::size_t c, double sum) { sum_[c] += sum; }
  // Folds what the lanes gathered into the figures (before merge() or finish()).
  void flush_lanes() {
    for (std::size_t c = 0; c < 4; ++c) {
      for (int i = 0; i < fastpath::kBatch; ++i) {
        sum_[c] += lanes_.sum[c][i];
        stats_.max_abs[c] = std::max(stats_.max_abs[c], lanes_.max[c][i]);
      }
    }
    for (int i = 0; i < fastpath::kBatch; ++i)
      stats_.max_ulp = std::max(stats_.max_ulp, lanes_.max_ulp[i]);
    lanes_ = Lanes{};
    for (std::size_t c = 0; c < 4; ++c) count_pending(c);
  }

  // bin_of()'s histogram: 32 bins per octave from 2^-60 to 2^20, one for zero, one for overflow.
  static constexpr int kMinExponent = -60, kMaxExponent = 20, kPerOctave = 32;
  static constexpr std::size_t kBins = (kMaxExponent - kMinExponent) * kPerOctave + 2;

  // Call once per value after its channels. Returns whether the value was beyond its bound.
  bool end_value() {
    const bool over = over_;
    ++stats_.count;
    if (over_) ++stats_.beyond_bound;
    if (unbounded_) ++stats_.unbounded;
    over_ = unbounded_ = false;
    return over;
  }
  // No values: as made, its histogram's memory kept.
  void clear() {
    stats_ = ErrorStats{};
    if (histogram_)
      for (auto& row : *histogram_) row.fill(0);
    pending_count_ = {};
    sum_ = {};
    lanes_ = Lanes{};
    n_ = {};
    over_ = unbounded_ = false;
  }
  // Adds `other`'s values to this builder's.
  void merge(const StatsBuilder& other) {
    stats_.count += other.stats_.count;
    stats_.beyond_bound += other.stats_.beyond_bound;
    stats_.unbounded += other.stats_.unbounded;
    stats_.max_ulp = std::max(stats_.max_ulp, other.stats_.max_ulp);
    for (std::size_t c = 0; c < 4; ++c) {
      sum_[c] += other.sum_[c];
      n_[c] += other.n_[c];
      stats_.max_abs[c] = std::max(stats_.max_abs[c], other.stats_.max_abs[c]);
      if (detailed_ && other.detailed_)
        for (std::size_t b = 0; b < kBins; ++b) (*histogram_)[c][b] += (*other.histogram_)[c][b];
    }
  }
  ErrorStats finish() const {
    ErrorStats s = stats_;
    for (std::size_t c = 0; c < 4; ++c) {
      if (n_[c] == 0) continue;
      s.mean_abs[c] = sum_[c] / static_cast<double>(n_[c]);
      if (detailed_) s.p99_abs[c] = std::min(percentile(c, 0.99), s.max_abs[c]);
    }
    // max(err * 255) over the values is (max err) * 255: rounding is monotone.
    if (detailed_) s.max_8bit_steps = s.max_abs_error() * 255.0;
    return s;
  }

 private:
  // The 99th percentile comes from a histogram with 32 bins per octave (reported as its bin's
  // upper edge: never under-stated, over-stated by at most 1/32).
  using Histogram = std::array<std::array<std::uint32_t, kBins>, 4>;

  // err = 1.f * 2^E: octave E, and the fraction's top five bits split it into 32 equal bins.
  static std::size_t bin_of(double err) {
    if (!(err > 0x1p-60)) return 0;
    if (!(err < 0x1p20)) return kBins - 1;
    const auto bits = std::bit_cast<std::uint64_t>(err);
    const auto octave =
        static_cast<std::size_t>(static_cast<int>(bits >> 52) - 1023 - kMinExponent);
    return 1 + octave * kPerOctave + static_cast<std::size_t>((bits >> 47) & 31U);
  }
  static double upper_edge(std::size_t bin) {
    if (bin == 0) return std::ldexp(1.0, kMinExponent);
    if (bin == kBins - 1) return std::numeric_limits<double>::infinity();
    const std::size_t octave = (bin - 1) / kPerOctave, within = (bin - 1) % kPerOctave;
    return std::ldexp(1.0 + static_cast<double>(within + 1) / kPerOctave,
                      kMinExponent + static_cast<int>(octave));
  }
  double percentile(std::size_t c, double q) const {
    const auto target = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n_[c])));
    std::size_t seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += (*histogram_)[c][b];
      if (seen >= target) return b == 0 ? 0.0 : upper_edge(b);
    }
    return stats_.max_abs[c];
  }

  void count_pending(std::size_t c) {
    if (pending_count_[c] == 0) return;  // (a builder that is not detailed has no histogram)
    std::uint32_t* h = (*histogram_)[c].data();
    const std::int32_t* bins = pending_[c].data();
    for (std::size_t i = 0; i < pending_count_[c]; ++i) ++h[bins[i]];
    pending_count_[c] = 0;
  }

  static constexpr std::size_t kPending = 512;
  ErrorStats stats_;
  std::unique_ptr<Histogram> histogram_;
  std::array<std::array<std::int32_t, kPending>, 4> pending_{};
  std::array<std::size_t, 4> pending_count_{};
  std::array<double, 4> sum_{};
  Lanes lanes_;
  std::array<std::size_t, 4> n_{};
  bool over_ = false, unbounded_ = false;
  bool detailed_ = true, judged_ = true;
};

}  // namespace shadecheck::check::detail
