// Rasterizer::span's depth test eight fragments at a time, included by rasterizer.cpp once per
// instruction set, after batch_ops.inc (see batch.h).
//
// Window z is the scalar code's arithmetic lane by lane, so each lane holds its bits. The hits
// are then tested in the vector where the outcome is plain: a pixel nothing has reached yet, or
// one whose winner is further than every triangle's depth_error (and the near-tie epsilon) from
// this fragment and which has no rival. There GL_LESS alone decides, and neither a rival nor a
// near tie can arise. Any other lane sends its batch through test_fragment(), the scalar test.
// NOLINTBEGIN(misc-definitions-in-headers)

// Eight PixelHits as 32 64-bit words, four per hit: the two indices, depth, rival_depth, and
// the word that holds fragments and flags.
static_assert(sizeof(PixelHit) == 32 && offsetof(PixelHit, depth) == 8 && offsetof(PixelHit, fragments) == 24);

// `row_end`: the row's width. A span's last batch may run past x_end (its lanes there are left as
// they are), but not past the row.
void depth_span(const DepthTest& t, const DepthPlane& plane, PixelHit* row, int x_begin, int x_end, int row_end) {
  const double py = plane.y + 0.5;
  // lambda.x + lambda.y * px + lambda.z * py: the last product is the same for the whole row.
  double at_y[3];
  for (std::size_t i = 0; i < 3; ++i) at_y[i] = plane.lambda[i].z * py;
  const std::int64_t self_bits = static_cast<std::uint32_t>(t.self);
  int x = x_begin;
  for (; x < x_end && x + kBatch <= row_end; x += kBatch) {
    const BatchBits valid = Batch{0, 1, 2, 3, 4, 5, 6, 7} < static_cast<double>(x_end - x);
    const Batch px = centres(x);
    Batch z = splat(0.0);
    for (std::size_t i = 0; i < 3; ++i) z += ((plane.lambda[i].x + plane.lambda[i].y * px) + at_y[i]) * plane.vz[i];
    if (t.format == DepthFormat::Float32) {
      z = to_doubles(to_floats(z));
    } else {
      for (int i = 0; i < kBatch; ++i) z[i] = quantise_depth(z[i], t.format);
    }
    PixelHit* hits = row + x;
    BatchBits w[4];
    std::memcpy(w, hits, sizeof w);
    const BatchBits lo01 = __builtin_shufflevector(w[0], w[1], 0, 4, 8, 12, 1, 5, 9, 13);
    const BatchBits lo23 = __builtin_shufflevector(w[2], w[3], 0, 4, 8, 12, 1, 5, 9, 13);
    const BatchBits hi01 = __builtin_shufflevector(w[0], w[1], 2, 6, 10, 14, 3, 7, 11, 15);
    const BatchBits hi23 = __builtin_shufflevector(w[2], w[3], 2, 6, 10, 14, 3, 7, 11, 15);
    const BatchBits ids = __builtin_shufflevector(lo01, lo23, 0, 1, 2, 3, 8, 9, 10, 11);
    const Batch depth = std::bit_cast<Batch>(__builtin_shufflevector(lo01, lo23, 4, 5, 6, 7, 12, 13, 14, 15));
    const BatchBits counts = __builtin_shufflevector(hi01, hi23, 4, 5, 6, 7, 12, 13, 14, 15);
    const BatchBits triangle = (ids << 32) >> 32, rival = ids >> 32;
    const BatchBits plain = (triangle < 0) | ((rival < 0) & (abs(z - depth) > t.plain_gap)) | ~valid;
    if (mask_bytes(plain) != ~std::uint64_t{0}) {
      for (int i = 0; i < std::min(kBatch, x_end - x); ++i) test_fragment(hits[i], z[i], t);
      continue;
    }
    const BatchBits wins = valid & (z < depth);
    const BatchBits new_ids = (wins & ((ids & ~std::int64_t{0xFFFFFFFF}) | self_bits)) | (~wins & ids);
    const BatchBits new_depth = std::bit_cast<BatchBits>(select(wins, z, depth));
    const BatchBits new_counts = counts - (valid & ((counts & 0xFFFF) != 0xFFFF));  // saturating at UINT16_MAX
    const BatchBits ids_depth01 = __builtin_shufflevector(new_ids, new_depth, 0, 1, 2, 3, 8, 9, 10, 11);
    const BatchBits ids_depth23 = __builtin_shufflevector(new_ids, new_depth, 4, 5, 6, 7, 12, 13, 14, 15);
    const BatchBits rest01 = __builtin_shufflevector(hi01, new_counts, 0, 1, 2, 3, 8, 9, 10, 11);
    const BatchBits rest23 = __builtin_shufflevector(hi23, new_counts, 0, 1, 2, 3, 12, 13, 14, 15);
    w[0] = __builtin_shufflevector(ids_depth01, rest01, 0, 4, 8, 12, 1, 5, 9, 13);
    w[1] = __builtin_shufflevector(ids_depth01, rest01, 2, 6, 10, 14, 3, 7, 11, 15);
    w[2] = __builtin_shufflevector(ids_depth23, rest23, 0, 4, 8, 12, 1, 5, 9, 13);
    w[3] = __builtin_shufflevector(ids_depth23, rest23, 2, 6, 10, 14, 3, 7, 11, 15);
    std::memcpy(hits, w, sizeof w);
  }
  for (; x < x_end; ++x) test_fragment(row[x], fragment_depth(plane, x, t.format), t);
}

// NOLINTEND(misc-definitions-in-headers)
