// The one-pass comparison's figures for eight pixels at a time (compare_pass.cpp's judge_one(),
// lane by lane), included by compare_pass.cpp after batch_ops.inc (see fastpath/batch.h).
// NOLINTBEGIN(misc-definitions-in-headers)

// StatsBuilder::add_as<D, Judging::AgainstBounds>() for one channel of eight values, a value per
// lane: sums and maxima gather in the builder's lanes; `over` and `unbounded` collect per lane what
// end_value() counts.
template <Detail D>
SHADECHECK_BATCH_INLINE void add_batch(StatsBuilder& b, std::size_t c, const Batch& observed,
                                       const Batch& exact, const Batch& bound, BatchBits& over,
                                       BatchBits& unbounded) {
  const Batch infinity = splat(std::numeric_limits<double>::infinity());
  // A NaN on either side is an infinite error (then the difference is NaN, as the scalar test
  // asks; the difference of two equal infinities stays NaN).
  const Batch err = select(is_nan(observed) | is_nan(exact), infinity, abs(observed - exact));
  StatsBuilder::Lanes& lanes = b.lanes();
  lanes.sum[c] += err;
  lanes.max[c] = keep_larger(lanes.max[c], err);
  if constexpr (D == Detail::Full) {
    // bin_of() lane by lane, then the counts one by one.
    const BatchBits bits = std::bit_cast<BatchBits>(err);
    // bin_of()'s 1 + (exponent - 1023 - kMinExponent) * 32 + the fraction's top five bits: with
    // the sign bit clear, bits >> 47 is exponent * 32 + those five bits.
    static_assert(StatsBuilder::kPerOctave == 32);
    BatchBits bin =
        (bits >> 47) - ((1023 + StatsBuilder::kMinExponent) * StatsBuilder::kPerOctave - 1);
    bin = (err < 0x1p20) ? bin : static_cast<std::int64_t>(StatsBuilder::kBins - 1);
    bin = (err > 0x1p-60) ? bin : 0;
    // Eight lanes in one bin (an exact channel: every error zero) are one count of eight: lane
    // by lane, each increment would wait for the one before at the same address.
    if (!any(bin != bin[0])) {
      b.histogram(c)[static_cast<std::size_t>(bin[0])] += kBatch;
    } else {
      const BatchInts bins = __builtin_convertvector(bin, BatchInts);
      std::memcpy(b.pending_bins(c), &bins, sizeof bins);
      b.add_pending(c);
    }
    // ulps32() lane by lane, its three cases selected; err / a at an infinite exact value is
    // err * 0 (+0, or NaN where err is infinite), without a division in every lane.
    const Batch a = abs(exact);
    const BatchBits exponent = (std::bit_cast<BatchBits>(a) >> 52) & 0x7FF;
    const Batch scaled = err * std::bit_cast<Batch>((1023 + 23 + 1023 - exponent) << 52);
    Batch ulps = select(a == infinity, err * 0.0, scaled);
    ulps = select(a >= 0x1p-126, ulps, err * 0x1p149);
    lanes.max_ulp =
        keep_larger(lanes.max_ulp, ulps);  // an error of 0 is 0 ULPs: the scalar test's err > 0
  }
  const BatchBits no_bound = !(bound < infinity);
  unbounded |= no_bound;
  over |= ~no_bound & (err > bound);
}

// The report's eight RGBA pixels from four channels, rgba[4 i + c] = channel[c][i].
SHADECHECK_BATCH_INLINE void store_rgba(float* rgba, const BatchFloat* channel) {
  const Floats16 rg = __builtin_shufflevector(channel[0], channel[1], 0, 8, 1, 9, 2, 10, 3, 11, 4,
                                              12, 5, 13, 6, 14, 7, 15);
  const Floats16 ba = __builtin_shufflevector(channel[2], channel[3], 0, 8, 1, 9, 2, 10, 3, 11, 4,
                                              12, 5, 13, 6, 14, 7, 15);
  const Floats16 half[2] = {
      __builtin_shufflevector(rg, ba, 0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23),
      __builtin_shufflevector(rg, ba, 8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30,
                              31)};
  std::memcpy(rgba, half, sizeof half);
}

// Eight pixels from x on, all covered and all drawn: judge_one()'s figures, a pixel per lane.
SHADECHECK_BATCH_INLINE void judge_batch(PassShare& s, const RowAnswers& a, std::size_t x, int y,
                                         std::size_t first, const RowPointers& row) {
  Batch observed[4], exact[4], bound[4], modeled[4];
  const float* backend = row.backend + 4 * x;
  observed[0] = load_channel<0>(backend);
  observed[1] = load_channel<1>(backend);
  observed[2] = load_channel<2>(backend);
  observed[3] = load_channel<3>(backend);
  for (std::size_t c = 0; c < 4; ++c) {
    exact[c] = load_batch(a.exact(c) + x);
    bound[c] = load_batch(a.bound(c) + x);
    modeled[c] = load_batch(a.modeled(c) + x);
  }
  BatchBits over{}, unbounded{}, model_over{}, model_unbounded{}, drift_over{}, drift_unbounded{},
      worst_may_change{};
  const Batch worst = splat(s.worst_ratio);
  const Batch infinity = splat(std::numeric_limits<double>::infinity());
  for (std::size_t c = 0; c < 4; ++c) {
    s.max_bound_lanes[c] = keep_larger(s.max_bound_lanes[c], bound[c]);
    s.bound_lanes[c] += bound[c];
    // A channel the backend, the exact answer and the model agree on in all eight pixels (a
    // colour channel the material leaves at zero, an alpha of one): every error is zero, so the
    // sums, maxima and ULPs stay as they are, nothing is over its bound, and the histogram's zero
    // bin gains eight. Only the bound's own test is left. (While the worst is still unset, a
    // zero error can become it: then the channel goes the long way. So do equal infinities,
    // whose difference is NaN.)
    if (s.worst_ratio >= 0.0 &&
        all((observed[c] == exact[c]) & (modeled[c] == exact[c]) & finite(exact[c]))) {
      const BatchBits no_bound = !(bound[c] < infinity);
      unbounded |= no_bound;
      model_unbounded |= no_bound;
      drift_unbounded |= no_bound;
      s.vs_exact.histogram(c)[0] += kBatch;
      continue;
    }
    add_batch<Detail::Full>(s.vs_exact, c, observed[c], exact[c], bound[c], over, unbounded);
    add_batch<Detail::Summary>(s.vs_model, c, observed[c], modeled[c], bound[c], model_over,
                               model_unbounded);
    add_batch<Detail::Summary>(s.model_exact, c, modeled[c], exact[c], bound[c], drift_over,
                               drift_unbounded);
    s.signed_lanes[c] += observed[c] - exact[c];
    // update_worst()'s ratio, the same division: only a lane above the worst so far (or NaN)
    // can become the worst, as the worst only grows.
    const Batch err = abs(observed[c] - exact[c]);
    const Batch ratio = select(is_nan(err), splat(std::numeric_limits<double>::infinity()),
                               err / select(bound[c] < 1e-30, splat(1e-30), bound[c]));
    worst_may_change |= ratio > worst;
  }
  s.compared += static_cast<std::size_t>(kBatch);
  // The builders' counts of values grow by the batches' values at the end of the pass
  // (PassTallies::batched); here only the rare value beyond its bound or without one is counted.
  s.batched += static_cast<std::size_t>(kBatch);
  if (any(over | unbounded | model_over | model_unbounded | drift_over | drift_unbounded)) {
    s.vs_exact.count_values(0, count(over), count(unbounded));
    s.vs_model.count_values(0, count(model_over), count(model_unbounded));
    s.model_exact.count_values(0, count(drift_over), count(drift_unbounded));
  }
  // std::max({x, y, z, w}) per pixel, then the rare pixel that is the largest so far.
  Batch largest = bound[0];
  for (std::size_t c = 1; c < 4; ++c) largest = keep_larger(largest, bound[c]);
  const BatchBits largest_may_change = largest > s.largest_bound;
  if (any(over | largest_may_change | worst_may_change))
    for (int i = 0; i < kBatch; ++i) {
      const auto px = x + static_cast<std::size_t>(i);
      if (over[i]) s.beyond.push_back(first + px);
      if (largest_may_change[i]) update_largest(s, largest[i], static_cast<int>(px), y, first + px);
      if (any(worst_may_change))  // in scan order, as judge_pixel() meets them
        for (int c = 0; c < 4; ++c)
          update_worst(s, observed[static_cast<std::size_t>(c)][i],
                       exact[static_cast<std::size_t>(c)][i], bound[static_cast<std::size_t>(c)][i],
                       static_cast<int>(px), y, c, first + px);
    }
  // The images: bounds as tolerance() stores them, the exact colour as floats, the heatmap's
  // largest colour error over red, green and blue.
  BatchFloat error{};
  for (std::size_t c = 0; c < 3; ++c) {
    const BatchFloat e = to_floats(abs(observed[c] - exact[c]));
    error = keep_larger(error, e);
  }
  if (row.bound) store_quads(glm::value_ptr(row.bound[x]), bound);
  if (row.rgba) {
    const BatchFloat rgba[4] = {to_floats(exact[0]), to_floats(exact[1]), to_floats(exact[2]),
                                to_floats(exact[3])};
    store_rgba(row.rgba + 4 * x, rgba);
  }
  if (row.model) {
    const BatchFloat rgba[4] = {to_floats(modeled[0]), to_floats(modeled[1]), to_floats(modeled[2]),
                                to_floats(modeled[3])};
    store_rgba(row.model + 4 * x, rgba);
  }
  if (row.error) std::memcpy(row.error + x, &error, sizeof error);
}

// Row y's pixel states: kCovered where the reference covers the pixel, kDrawn where the backend
// drew it.
constexpr std::uint8_t kCovered = 1, kDrawn = 2;
SHADECHECK_BATCH_INLINE void pixel_states(const RowAnswers& a, const float* backend,
                                          std::uint8_t* state) {
  using Bytes = std::uint8_t __attribute__((vector_size(8), aligned(1)));
  const std::size_t width = a.width();
  const std::uint8_t* covered = a.covered();
  std::size_t x = 0;
  for (; x + kBatch <= width; x += kBatch) {
    const BatchBits drawn =
        load_channel<3>(backend + 4 * x) != static_cast<double>(kCoverageSentinelAlpha);
    Bytes c;
    std::memcpy(&c, covered + x, sizeof c);
    const Bytes st = c | (__builtin_convertvector(drawn, Bytes) & kDrawn);
    std::memcpy(state + x, &st, sizeof st);
  }
  for (; x < width; ++x)
    state[x] = static_cast<std::uint8_t>(
        covered[x] | (backend[4 * x + 3] != kCoverageSentinelAlpha ? kDrawn : 0));
}

// The end of the run of pixels in state[x]'s state from x on: eight states compared at a time.
SHADECHECK_BATCH_INLINE std::size_t run_end(const std::uint8_t* state, std::size_t x,
                                            std::size_t width) {
  const std::uint64_t eight = state[x] * 0x0101010101010101ULL;
  std::size_t end = x + 1;
  for (std::uint64_t next; end + 8 <= width; end += 8) {
    std::memcpy(&next, state + end, sizeof next);
    if (next != eight) break;
  }
  while (end < width && state[end] == state[x]) ++end;
  return end;
}

// One row, in runs of pixels in one state: covered and drawn go in batches (their tail one by
// one), neither is the background, and the rest are coverage mismatches.
void judge_row(PassShare& s, const RowAnswers& a, int y, std::size_t first, const RowPointers& row,
               const glm::vec4& clear) {
  const std::size_t width = a.width();
  s.state.resize(width);
  std::uint8_t* state = s.state.data();
  pixel_states(a, row.backend, state);
  for (std::size_t x = 0; x < width;) {
    const std::uint8_t here = state[x];
    const std::size_t end = run_end(state, x, width);
    if (here == (kCovered | kDrawn)) {
      for (; x + kBatch <= end; x += kBatch) judge_batch(s, a, x, y, first, row);
      for (; x < end; ++x) judge_one(s, a, x, y, first + x, row, clear);
    } else if (here == 0) {
      // Neither side draws: the images hold the clear colour, a zero bound and no error, and
      // nothing is counted.
      if (glm::dvec4* bound = row.bound) std::fill(bound + x, bound + end, glm::dvec4(0.0));
      for (float* rgba : {row.rgba, row.model})
        if (rgba != nullptr)
          for (std::size_t px = x; px < end; ++px)
            std::memcpy(rgba + 4 * px, glm::value_ptr(clear), 4 * sizeof(float));
      if (float* error = row.error) std::fill(error + x, error + end, 0.0F);
      x = end;
    } else {
      for (; x < end; ++x) judge_one(s, a, x, y, first + x, row, clear);
    }
  }
}

// NOLINTEND(misc-definitions-in-headers)
