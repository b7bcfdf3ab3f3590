// The fragments of a per-fragment program (Listing 8.5), eight at a time: stages.h's
// fragment_stage() itself, run on lanes of the model's number type and of BoundedLanes
// (bounded.h's rules on batches), which gives the exact answer and Propagation::bound_at's bound
// at once. The model's lane types below carry precision.h's rules onto eight fragments;
// tests/check/compare_pass_test.cpp holds every lane to the scalar code's bits. Included by
// frame_reference.cpp after per_vertex_batch.inc. The robust normalize (the extremes study's
// variants) branches per value and stays scalar.
// NOLINTBEGIN(misc-definitions-in-headers)

// The instruction set's square root on floats (batch_value_ops.inc's on doubles says why).
SHADECHECK_BATCH_INLINE BatchFloat sqrt_lanes(const BatchFloat& x) {
  BatchFloat r;
  float lanes[kBatch];
  std::memcpy(lanes, &x, sizeof lanes);
  for (int i = 0; i < kBatch; i += 4)
    _mm_storeu_ps(lanes + i, _mm_sqrt_ps(_mm_loadu_ps(lanes + i)));
  std::memcpy(&r, lanes, sizeof r);
  return r;
}

// Sixteen floats as two batches' halves, and back.
SHADECHECK_BATCH_INLINE Floats16 join(const BatchFloat& low, const BatchFloat& high) {
  return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}
SHADECHECK_BATCH_INLINE BatchFloat half_of(const Floats16& v, int h) {
  return h == 0 ? __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7)
                : __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
}
SHADECHECK_BATCH_INLINE Floats16 sqrt_lanes(const Floats16& x) {
  return join(sqrt_lanes(half_of(x, 0)), sqrt_lanes(half_of(x, 1)));
}
// round_half() of sixteen floats (batch_ops.inc's, the same tests).
SHADECHECK_BATCH_INLINE Floats16 round_half(const Floats16& x) {
  return join(round_half(half_of(x, 0)), round_half(half_of(x, 1)));
}

// The models' number types on lanes: precision.h's double, float and Half, and bounded.h's
// BoundedValue, one value per fragment. lighting.h's and stages.h's templates run on them, so the
// fragment stage is the one text every path evaluates. kBatchesOf: how many batches one value
// holds side by side; batch_of(x, h): the h-th as doubles. The float models hold two, sixteen
// fragments in one register: their arithmetic's latency (the fp16 model's roundings, one after
// every operation, above all) is then spent once for both. A type's constructor from a double
// is the model's constant (every lane the same).

// double: the exact model.
struct ExactLanes {
  Batch v;
  ExactLanes() = default;
  SHADECHECK_BATCH_INLINE ExactLanes(const Batch& lanes) : v(lanes) {}  // NOLINT(*-explicit-*)
  SHADECHECK_BATCH_INLINE explicit ExactLanes(double x) : v(splat(x)) {}
};
SHADECHECK_BATCH_INLINE ExactLanes operator+(const ExactLanes& a, const ExactLanes& b) {
  return {a.v + b.v};
}
SHADECHECK_BATCH_INLINE ExactLanes operator-(const ExactLanes& a, const ExactLanes& b) {
  return {a.v - b.v};
}
SHADECHECK_BATCH_INLINE ExactLanes operator*(const ExactLanes& a, const ExactLanes& b) {
  return {a.v * b.v};
}
SHADECHECK_BATCH_INLINE ExactLanes gl_max(const ExactLanes& a, const ExactLanes& b) {
  return {select(a.v < b.v, b.v, a.v)};
}
SHADECHECK_BATCH_INLINE ExactLanes inversesqrt(const ExactLanes& x) {
  return {1.0 / sqrt_lanes(x.v)};
}

// float: highp (Fp32).
struct FloatLanes {
  Floats16 v;
  FloatLanes() = default;
  SHADECHECK_BATCH_INLINE FloatLanes(const Floats16& lanes) : v(lanes) {}  // NOLINT(*-explicit-*)
  SHADECHECK_BATCH_INLINE explicit FloatLanes(double x) : v(Floats16{} + static_cast<float>(x)) {}
};
SHADECHECK_BATCH_INLINE FloatLanes operator+(const FloatLanes& a, const FloatLanes& b) {
  return {a.v + b.v};
}
SHADECHECK_BATCH_INLINE FloatLanes operator-(const FloatLanes& a, const FloatLanes& b) {
  return {a.v - b.v};
}
SHADECHECK_BATCH_INLINE FloatLanes operator*(const FloatLanes& a, const FloatLanes& b) {
  return {a.v * b.v};
}
SHADECHECK_BATCH_INLINE FloatLanes gl_max(const FloatLanes& a, const FloatLanes& b) {
  return {a.v < b.v ? b.v : a.v};
}
SHADECHECK_BATCH_INLINE FloatLanes inversesqrt(const FloatLanes& x) {
  return {1.0F / sqrt_lanes(x.v)};
}

// Half: precision.h's Binary16 carried in floats, each operation rounded once to binary16. An
// operation on two binary16 values in float, then rounded to binary16, is Half's
// exact-then-rounded result: a product of two 11-bit significands is exact in float's 24 bits,
// and a sum or difference rounded to 24 bits and then to 11 rounds as it would at once
// (24 >= 2 x 11 + 1, Figueroa's condition for innocuous double rounding; every such result is
// far inside float's range). inversesqrt is not such an operation, but over the model's every
// value (every binary16 but the subnormals) 1/sqrt in float, then rounded, gives Half's 1/sqrt
// in double, then rounded: tests/reference/half_round_test.cpp holds all of them.
struct HalfLaneOps {
  using Value = Floats16;
  SHADECHECK_BATCH_INLINE static Floats16 splat(double x) {
    return Floats16{} + static_cast<float>(x);
  }
  SHADECHECK_BATCH_INLINE static Floats16 sqrt(const Floats16& x) { return sqrt_lanes(x); }
  template <class Mask>
  SHADECHECK_BATCH_INLINE static Floats16 select(const Mask& yes_where, const Floats16& yes,
                                                 const Floats16& no) {
    return yes_where ? yes : no;
  }
  SHADECHECK_BATCH_INLINE static Floats16 nearest(const Floats16& x) { return round_half(x); }
};
using HalfLanes = Binary16<HalfLaneOps>;

template <class T>
inline constexpr int kBatchesOf = 1;
template <>
inline constexpr int kBatchesOf<FloatLanes> = 2;
template <>
inline constexpr int kBatchesOf<HalfLanes> = 2;
SHADECHECK_BATCH_INLINE Batch batch_of(const ExactLanes& x, int) { return x.v; }
SHADECHECK_BATCH_INLINE Batch batch_of(const FloatLanes& x, int h) {
  return to_doubles(half_of(x.v, h));
}
SHADECHECK_BATCH_INLINE Batch batch_of(const HalfLanes& x, int h) {
  return to_doubles(half_of(x.value(), h));
}

// bounded.h's rules on eight fragments at once.
using BoundedLanes = Bounded<BatchOps>;

// The batched kernels run only programs whose normalize is GLSL's (prepare_batches() sends the
// extremes study's robust variants one fragment at a time), so on lanes lighting.h's normalize_as()
// is normalize() whatever the flag says.
template <class T>
concept OnLanes = std::is_same_v<T, ExactLanes> || std::is_same_v<T, FloatLanes> ||
    std::is_same_v<T, HalfLanes> || std::is_same_v<T, BoundedLanes>;
template <OnLanes T>
SHADECHECK_BATCH_INLINE Vec3<T> normalize_as(const Vec3<T>& v, bool) {
  return normalize(v);
}

// The fragment stage (stages.h) of a per-fragment program, in the model's type: in[] holds
// v_Color, v_Position and v_Normal as the stage reads them.
template <class T>
SHADECHECK_BATCH_INLINE Vec4<T> shade(const detail::Program<T>& program, const T* in) {
  const detail::Varyings<T> varyings{
      {in[0], in[1], in[2], in[3]}, {in[4], in[5], in[6]}, {in[7], in[8], in[9]}, {}};
  return detail::fragment_stage(program, varyings);
}

// The program a batch's fragment stage runs: the switches, and the light's uniforms (doubles,
// each its model's value) into every lane of the model's type (the constructor from a double
// leaves a model's own values as they are). The bounded uniforms' values are the exact ones.
template <class T>
detail::Program<T> lane_program(const PerFragmentProgram& p, const LightValues& value,
                                const LightValues* error = nullptr,
                                const ArithmeticBounds* arithmetic = nullptr) {
  auto v3 = [&](const double* v, const double* e) {
    if constexpr (std::is_same_v<T, BoundedLanes>)
      return Vec3<T>{T{splat(v[0]), splat(e[0]), arithmetic},
                     T{splat(v[1]), splat(e[1]), arithmetic},
                     T{splat(v[2]), splat(e[2]), arithmetic}};
    else
      return Vec3<T>{T(v[0]), T(v[1]), T(v[2])};
  };
  const LightValues& e = error != nullptr ? *error : value;
  detail::Program<T> program;
  program.per_fragment = true;
  program.normalize_interpolated_normal = p.normalize_normal;
  LightUniforms<T>& light = program.lighting.lights.emplace_back();
  light.kind = p.point_light ? scene::LightKind::Point : scene::LightKind::Directional;
  light.color = v3(value.color, e.color);
  light.direction = v3(value.direction, e.direction);
  light.position = v3(value.position, e.position);
  SurfaceTerms<T>& terms = program.lighting.terms;
  terms.clamp_cosine = p.clamp_cosine;
  terms.has_ambient = p.has_ambient;
  terms.ambient = v3(value.ambient, e.ambient);
  return program;
}

// The interpolated varyings `which` as the model reads them: in I (float, or double for the
// Exact model), then in the model's type; w holds kBatchesOf<T> batches' weights.
template <class T, std::size_t N>
SHADECHECK_BATCH_INLINE void model_inputs(const BatchWeights* w, const FragmentVertices& v,
                                          const Components<N>& which, T* in) {
  if constexpr (std::is_same_v<T, ExactLanes>) {
    for (const std::size_t j : which)
      in[j] = {detail::interpolated(w[0].source[0], w[0].source[1], w[0].source[2], v.model[0][j],
                                    v.model[1][j], v.model[2][j])};
  } else {
    Floats16 b[3];
    for (std::size_t k = 0; k < 3; ++k)
      b[k] = join(to_floats(w[0].source[k]), to_floats(w[1].source[k]));
    for (const std::size_t j : which) {
      const auto f = [](double operand) { return static_cast<float>(operand); };
      const Floats16 r = detail::interpolated(b[0], b[1], b[2], f(v.model[0][j]), f(v.model[1][j]),
                                              f(v.model[2][j]));
      if constexpr (std::is_same_v<T, FloatLanes>)
        in[j] = {r};
      else
        in[j] = HalfLanes::nearest(r);
    }
  }
}

// A run of fragments of one triangle, x in [x0, x1) of row y, the model in T.
//
// The exact answer is the bound's own value. BoundedLanes computes its values with the exact
// model's operations, and here it reads the exact evaluation's inputs (the varyings interpolated
// in double, the light's exact uniforms), so its values are the exact evaluation's, bit for bit.
// Its errors are Propagation::bound_at's: they read a value only through its magnitude, and the
// propagation's own values (read_two()'s sums, the bounded uniforms) are these up to the sign of
// a zero (its sums start from +0; tests/reference/tolerance_test.cpp holds them to the exact
// evaluation's).
template <class T>
SHADECHECK_BATCH_INLINE void per_fragment_run_in(
    const PerFragmentProgram& p, const detail::TriangleWeights& weights, const FragmentVertices& v,
    const detail::Propagation& bounds, const detail::Propagation::TriangleVaryings& bounded, int y,
    int x0, int x1, RowAnswers& out) {
  const double cy = y + 0.5;
  const detail::Propagation::ReadAndStore k = bounds.read_and_store();
  const detail::Program<T> model_program = lane_program<T>(p, p.model);
  const detail::Program<BoundedLanes> bounded_program =
      lane_program<BoundedLanes>(p, p.exact, &p.bounded_error, p.arithmetic);
  constexpr std::size_t kComponents = FragmentVertices::kComponents;
  constexpr auto read = first_components<kComponents>();
  constexpr int kBatches = kBatchesOf<T>;
  for (int x = x0; x < x1; x += kBatch * kBatches) {
    // The model: the varyings as it interpolates and reads them, then the stage, for kBatches
    // batches at once (a second one past the run's end is computed and left).
    Batch cx[kBatches];
    BatchWeights w[kBatches];
    for (int h = 0; h < kBatches; ++h) {
      cx[h] = centres(x + kBatch * h);
      w[h] = batch_weights(weights, cx[h], cy);
    }
    T model_in[kComponents];
    model_inputs(w, v, read, model_in);
    const Vec4<T> model_colour = shade(model_program, model_in);
    const T model_out[4] = {model_colour.x, model_colour.y, model_colour.z, model_colour.w};
    for (int h = 0; h < kBatches && x + kBatch * h < x1; ++h) {
      // Exact and bounded: the varyings interpolated in double, with the bounds read_two() gives
      // them; then the stage, then the store.
      const BatchWeights& wh = w[h];
      Batch exact[kComponents], error[kComponents];
      for (const std::size_t j : read)
        exact[j] = detail::interpolated(wh.source[0], wh.source[1], wh.source[2], v.exact[0][j],
                                        v.exact[1][j], v.exact[2][j]);
      read_varyings(k, bounded, weights, wh, read, exact, error);
      BoundedLanes bounded_in[kComponents];
      for (std::size_t j = 0; j < kComponents; ++j)
        bounded_in[j] = {exact[j], error[j], p.arithmetic};
      const Vec4<BoundedLanes> bounded_colour = shade(bounded_program, bounded_in);
      const BoundedLanes bounded_out[4] = {bounded_colour.x, bounded_colour.y, bounded_colour.z,
                                           bounded_colour.w};
      const auto at = static_cast<std::size_t>(x + kBatch * h);
      for (std::size_t c = 0; c < 4; ++c) {
        store_batch(out.exact(c) + at, bounded_out[c].value());
        store_batch(out.modeled(c) + at, batch_of(model_out[c], h));  // RGBA32F holds each exactly
        store_batch(out.bound(c) + at,
                    k.stored(abs(bounded_out[c].value()), bounded_out[c].error()));
      }
    }
  }
}

void per_fragment_run(const PerFragmentProgram& p, const detail::TriangleWeights& weights,
                      const FragmentVertices& v, const detail::Propagation& bounds,
                      const detail::Propagation::TriangleVaryings& bounded, int y, int x0, int x1,
                      RowAnswers& out) {
  const auto run = [&]<class T>(T) {
    per_fragment_run_in<T>(p, weights, v, bounds, bounded, y, x0, x1, out);
  };

  switch (p.model_kind) {
    case ColourRounding::Double:
      run(ExactLanes{});
      break;
    case ColourRounding::Float:
      run(FloatLanes{});
      break;
    case ColourRounding::FloatThenHalf:
      run(HalfLanes{});
      break;
  }
}

// NOLINTEND(misc-definitions-in-headers)
