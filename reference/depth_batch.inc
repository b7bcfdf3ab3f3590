// Rasterizer::span's depth test eight fragments at a time, included by rasterizer.cpp after
// batch_ops.inc (see fastpath/batch.h).
//
// Window z is the scalar code's arithmetic lane by lane, so each lane holds its bits. The hits
// are then tested in the vector where the outcome is plain: a pixel nothing has reached yet, or
// one whose winner is further than every triangle's depth_error (and the near-tie epsilon) from
// this fragment and which has no rival. There GL_LESS alone decides, and neither a rival nor a
// near tie can arise. Any other lane sends its batch through test_fragment(), the scalar test.
// NOLINTBEGIN(misc-definitions-in-headers)

// `row_end`: the row's width. A span's last batch may run past x_end (its lanes there are left as
// they are), but not past the row.
void depth_span(const DepthTest& t, const DepthPlane& plane, const HitPlanes::At& row, int x_begin,
                int x_end, int row_end) {
  using Counts = std::uint16_t __attribute__((vector_size(16), aligned(2)));
  const double py = plane.y + 0.5;
  // lambda.x + lambda.y * px + lambda.z * py: the last product is the same for the whole row.
  double at_y[3];
  for (std::size_t i = 0; i < 3; ++i) at_y[i] = plane.lambda[i].z * py;
  const BatchBits self = BatchBits{} + static_cast<std::int64_t>(t.self);
  int x = x_begin;
  for (; x < x_end && x + kBatch <= row_end; x += kBatch) {
    const auto at = static_cast<std::size_t>(x);
    const BatchBits valid = Batch{0, 1, 2, 3, 4, 5, 6, 7} < static_cast<double>(x_end - x);
    const Batch px = centres(x);
    Batch z = splat(0.0);
    for (std::size_t i = 0; i < 3; ++i)
      z += ((plane.lambda[i].x + plane.lambda[i].y * px) + at_y[i]) * plane.vz[i];
    if (t.format == DepthFormat::Float32) {
      z = to_doubles(to_floats(z));
    } else {
      for (int i = 0; i < kBatch; ++i) z[i] = quantise_depth(z[i], t.format);
    }
    BatchInts winner32, rival32;
    std::memcpy(&winner32, row.triangle + at, sizeof winner32);
    std::memcpy(&rival32, row.rival + at, sizeof rival32);
    const BatchBits winner = __builtin_convertvector(winner32, BatchBits);
    const BatchBits rival = __builtin_convertvector(rival32, BatchBits);
    const Batch depth = load_batch(row.depth + at);
    const BatchBits plain = (winner < 0) | ((rival < 0) & (abs(z - depth) > t.plain_gap)) | ~valid;
    if (!all(plain)) {
      for (int i = 0; i < std::min(kBatch, x_end - x); ++i)
        test_fragment(row, at + static_cast<std::size_t>(i), z[i], t);
      continue;
    }
    const BatchBits wins = valid & (z < depth);
    const BatchInts new_winner =
        __builtin_convertvector((wins & self) | (~wins & winner), BatchInts);
    std::memcpy(row.triangle + at, &new_winner, sizeof new_winner);
    store_batch(row.depth + at, select(wins, z, depth));
    Counts counts;
    std::memcpy(&counts, row.fragments + at, sizeof counts);
    // One more in each valid lane, saturating at UINT16_MAX (a comparison's lanes are all ones).
    using Shorts = std::int16_t __attribute__((vector_size(16)));
    const Counts more =
        std::bit_cast<Counts>(__builtin_convertvector(valid, Shorts) & (counts != 0xFFFF));
    counts -= more;
    std::memcpy(row.fragments + at, &counts, sizeof counts);
  }
  for (; x < x_end; ++x)
    test_fragment(row, static_cast<std::size_t>(x), fragment_depth(plane, x, t.format), t);
}

// NOLINTEND(misc-definitions-in-headers)
