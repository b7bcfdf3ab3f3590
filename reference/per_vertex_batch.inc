// The fragments of a per-vertex program (its fragment stage passes v_Color through), eight at a
// time: the weights (triangle_weights.h's weigh), the colour's interpolation and
// Propagation::bound_at, operation for operation and lane by lane, so each lane holds the
// scalar code's bits. Included by frame_reference.cpp after batch_value_ops.inc (see
// fastpath/batch.h).
// NOLINTBEGIN(misc-definitions-in-headers)

// The weights of eight fragments of one row, a pixel per lane (triangle_weights.h's weigh).
struct BatchWeights {
  // C arrays: a template argument would drop Batch's alignment. Not zeroed: weigh() writes
  // every lane, and zeroing 576 bytes a batch showed in the profile.
  Batch linear[3], perspective[3], source[3];
};

SHADECHECK_BATCH_INLINE BatchWeights batch_weights(const detail::TriangleWeights& t, const Batch& x,
                                                   double y) {
  BatchWeights w;
  detail::weigh<BatchOps>(t, x, y, w);
  return w;
}

// The varying components a batch reads: the first N.
template <std::size_t N>
using Components = std::array<std::size_t, N>;
template <std::size_t N>
constexpr Components<N> first_components() {
  Components<N> which{};
  for (std::size_t j = 0; j < N; ++j) which[j] = j;
  return which;
}

// Propagation::bound_at's reading of the varying components `which` (read_two()): the bound on
// each component's error as the fragment stage reads it. `exact` holds the components as the
// exact evaluation interpolates them, in double. read_two()'s own sums of the propagation's
// vertex values are these up to the sign of a zero (they start from +0), and the bound reads
// them only through their magnitude.
template <std::size_t N>
SHADECHECK_BATCH_INLINE void read_varyings(const detail::Propagation::ReadAndStore& k,
                                           const detail::Propagation::TriangleVaryings& t,
                                           const detail::TriangleWeights& weights,
                                           const BatchWeights& w, const Components<N>& which,
                                           const Batch* exact, Batch* error_out) {
  // The fragment's 1/w and its sum of |lambda_k|, as bound_at() sums them.
  Batch q = splat(0.0), weight_sum = splat(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    q += weights.q[i] * w.linear[i];
    weight_sum += abs(w.linear[i]);
  }
  const Batch abs_q = abs(q);
  const Batch source_abs[3] = {abs(w.source[0]), abs(w.source[1]), abs(w.source[2])};
  for (const std::size_t j : which) {
    const Batch magnitude_of_value = abs(exact[j]);
    const double vertex_value[3] = {t.value[0][j], t.value[1][j], t.value[2][j]};
    const double vertex_error[3] = {t.error[0][j], t.error[1][j], t.error[2][j]};
    Batch arithmetic = splat(0.0);
    if (k.interpolation_u > 0.0)
      arithmetic = perspective_interpolation_error(magnitude_of_value, abs_q, weight_sum,
                                                   t.plane_error[j], t.w_plane_error, detail::kU32);
    error_out[j] = k.read(
        magnitude_of_value,
        k.interpolated<Batch>(source_abs, vertex_value, vertex_error, arithmetic, t.tri->clipped));
  }
}

// Propagation::bound_at for these fragments of a per-vertex program: v_Color read, then stored.
template <std::size_t N>
SHADECHECK_BATCH_INLINE void colour_bounds(const detail::Propagation::ReadAndStore& k,
                                           const detail::Propagation::TriangleVaryings& t,
                                           const detail::TriangleWeights& weights,
                                           const BatchWeights& w, const Components<N>& channels,
                                           const Batch* exact, Batch* out) {
  Batch error[4];
  read_varyings(k, t, weights, w, channels, exact, error);
  for (const std::size_t j : channels) out[j] = k.stored(abs(exact[j]), error[j]);
}

// A run of fragments of one triangle, x in [x0, x1) of row y.
void per_vertex_run(const detail::TriangleWeights& weights, const VertexColours& colours,
                    ColourRounding rounding, const detail::Propagation& bounds,
                    const detail::Propagation::TriangleVaryings& bounded, int y, int x0, int x1,
                    RowAnswers& out) {
  const double cy = y + 0.5;
  const detail::Propagation::ReadAndStore k = bounds.read_and_store();
  constexpr auto channels = first_components<4>();
  for (int x = x0; x < x1; x += kBatch) {
    const Batch cx = centres(x);
    const BatchWeights w = batch_weights(weights, cx, cy);
    const auto& b = w.source;
    const BatchFloat b0 = to_floats(b[0]), b1 = to_floats(b[1]), b2 = to_floats(b[2]);
    Batch exact[4], bound[4], modeled[4];
    for (const std::size_t c : channels) {
      const auto& e = colours.exact[c];
      exact[c] = detail::interpolated(b[0], b[1], b[2], e[0], e[1], e[2]);
    }
    colour_bounds(k, bounded, weights, w, channels, exact, bound);
    for (const std::size_t c : channels) {
      const auto& v = colours.model[c];
      if (rounding == ColourRounding::Double) {
        modeled[c] = detail::interpolated(b[0], b[1], b[2], v[0], v[1], v[2]);
      } else {
        const auto f = [](double operand) { return static_cast<float>(operand); };
        BatchFloat m = detail::interpolated(b0, b1, b2, f(v[0]), f(v[1]), f(v[2]));
        if (rounding == ColourRounding::FloatThenHalf) m = round_half(m);
        modeled[c] = to_doubles(m);
      }
    }
    const auto at = static_cast<std::size_t>(x);
    for (std::size_t c = 0; c < 4; ++c) {
      store_batch(out.exact(c) + at, exact[c]);
      store_batch(out.modeled(c) + at, modeled[c]);
      store_batch(out.bound(c) + at, bound[c]);
    }
  }
}

// NOLINTEND(misc-definitions-in-headers)
