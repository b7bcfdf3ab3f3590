// The propagation of error bounds behind tolerance(): the vertex stage once per vertex in
// BoundedValue, then any pixel on demand. tolerance.cpp uses it pixel by pixel over an image;
// FrameReference uses it inside its one pass over a frame, with the weights it has already
// computed for the exact and modelled evaluations. The derivation is in tolerance.h.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "reference/lanes.h"
#include "reference/plane_setup.h"
#include "reference/stages.h"
#include "reference/tolerance.h"

namespace shadecheck::reference::detail {

inline constexpr double kU32 =
    0x1p-24;  // fp32 unit roundoff: uploads, interpolation, the RGBA32F store

// One error source at a time (breakdown) or all of them (the bound).
struct SourceMask {
  std::array<bool, kErrorSources> on{};
  bool has(ErrorSource s) const { return on[static_cast<std::size_t>(s)]; }
  static SourceMask all() {
    SourceMask m;
    m.on.fill(true);
    return m;
  }
  static SourceMask only(ErrorSource s) {
    SourceMask m;
    m.on[static_cast<std::size_t>(s)] = true;
    return m;
  }
};

// Holds the ArithmeticBounds its BoundedValues point to, so it stays in place.
class Propagation {
 public:
  // `image` supplies coverage for pixel(); bound_at() does not read it.
  Propagation(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
              const ReferenceImage& image, const ToleranceOptions& options, SourceMask mask);
  Propagation(const Propagation&) = delete;
  Propagation& operator=(const Propagation&) = delete;

  // The bound at pixel (x, y) of `image` (zero where nothing is drawn).
  glm::dvec4 pixel(int x, int y) const;
  // The bound of a fragment of `tri` shaded with weights `w`.
  glm::dvec4 bound_at(const RasterTriangle& tri, const FragmentWeights& w) const;

  // What bound_at() reads of one triangle's vertices, gathered once for all its fragments: per
  // interpolated component (v_Color's four, then v_Position's and v_Normal's three, then the
  // texture coordinate's two), the source vertices' values and error bounds, and the drawn
  // triangle's vertex values (for a clipped triangle, the clipper's combinations of the source
  // values).
  struct TriangleVaryings {
    static constexpr std::size_t kComponents = 12;
    const RasterTriangle* tri = nullptr;
    // 10 for per-fragment programs, which read the first three varyings, 12 for textured ones.
    std::size_t components = 4;
    // Per vertex, the components side by side, so that two neighbours fill a pair of lanes.
    std::array<std::array<double, kComponents>, 3> value{}, error{}, drawn{};
    // The backend's evaluation of each component's plane of s/w and of the 1/w plane, bounded
    // over the triangle's fragments (plane_setup.h); zero where interpolation is not an error
    // source.
    std::array<PlaneError, kComponents> plane_error{};
    PlaneError w_plane_error;
  };
  void gather(const RasterTriangle& tri, TriangleVaryings& out) const;
  // bound_at() with the triangle's vertices gathered: the same arithmetic, the same result.
  glm::dvec4 bound_at(const TriangleVaryings& t, const FragmentWeights& w) const;

  // What bound_at() applies where a varying is interpolated, where the fragment stage reads it
  // and where the framebuffer stores the result: the rules written once for bound_at(), which
  // runs them on two components of a fragment (Lanes), and for the batched kernels
  // (reference/per_vertex_batch.inc, reference/per_fragment_batch.inc), which run them on one
  // component of eight fragments. V: a double or a GCC vector of them; W and X: the weights'
  // and the vertices' types, one of them V and the other V or double.
  struct ReadAndStore {
    double interpolation_u, read_u, read_floor, max_finite, framebuffer_u;

    // The interpolation's bound on a component: the vertices' own errors, weighted by the
    // source weights' magnitudes, plus `arithmetic`, Mesa's plane evaluation's error
    // (plane_setup.h), and for a clipped triangle the clipper's combinations of the source
    // values (four fp32 roundings of the sum of |w_v x_v|). Every term is at least +0.
    template <class V, class W, class X>
    [[gnu::always_inline]] V interpolated(const W (&source_abs)[3], const X (&value)[3],
                                          const X (&error)[3], V arithmetic, bool clipped) const {
      const V propagated =
          (source_abs[0] * error[0] + source_abs[1] * error[1]) + source_abs[2] * error[2];
      if (clipped && interpolation_u > 0.0) {
        const V sum_abs =
            (source_abs[0] * magnitude_of(value[0]) + source_abs[1] * magnitude_of(value[1])) +
            source_abs[2] * magnitude_of(value[2]);
        arithmetic += 4.0 * interpolation_u * sum_abs;
      }
      return propagated + arithmetic;
    }
    // The bound as the fragment stage reads the component, `abs_value` its magnitude: one
    // conversion into the stage's format (relative read_u, absolute read_floor), infinite
    // beyond the format's range.
    template <class V>
    [[gnu::always_inline]] V read(const V& abs_value, const V& interpolated) const {
      const V magnitude = abs_value + interpolated;
      const V error = interpolated + read_u * magnitude + read_floor;
      return magnitude > max_finite ? V{} + std::numeric_limits<double>::infinity() : error;
    }
    // The bound on a channel once the RGBA32F framebuffer has stored it.
    template <class V>
    [[gnu::always_inline]] V stored(const V& abs_value, const V& error) const {
      return error + framebuffer_u * (abs_value + error);
    }

   private:
    template <class X>
    static X magnitude_of(const X& x) {
      if constexpr (std::is_same_v<X, double>)
        return std::fabs(x);
      else
        return abs(x);
    }
  };
  ReadAndStore read_and_store() const {
    return {interpolation_u_, read_u_, read_u_ > 0.0 ? fragment_.absolute_floor : 0.0,
            fragment_.max_finite, framebuffer_u_};
  }

  // The fragment stage's uniforms as bounds, and the arithmetic its values obey.
  const Program<BoundedValue>& fragment_program() const { return fragment_program_; }
  const ArithmeticBounds* fragment_arithmetic() const { return &fragment_; }

  const std::vector<Varyings<BoundedValue>>& varyings() const { return varyings_; }

 private:
  // Components `first` and `first + 1` as the fragment stage reads them: the interpolated value
  // and its bound, one component per lane (the scalar derivation's operations, so its bits).
  // `abs_q` is the fragment's interpolated 1/w, in magnitude, and `weight_sum` the sum of its
  // screen-linear barycentrics' magnitudes.
  [[gnu::always_inline]] inline void read_two(const TriangleVaryings& t, std::size_t first,
                                              const FragmentWeights& w, double abs_q,
                                              double weight_sum, Lanes& value, Lanes& error) const;

  static double flushable(double x, double smallest) {
    const double a = std::fabs(x);
    return a > 0.0 && a < smallest ? a : 0.0;
  }

  const scene::Mesh& mesh_;
  const ReferenceImage& image_;
  ArithmeticBounds vertex_, fragment_;
  double upload_vertex_u_ = 0, upload_fragment_u_ = 0, attribute_vertex_u_ = 0;
  double interpolation_u_ = 0, read_u_ = 0, framebuffer_u_ = 0;
  double vertex_smallest_ = 0, fragment_smallest_ = 0;
  Program<BoundedValue> fragment_program_;
  std::vector<Varyings<BoundedValue>> varyings_;
};

// What transform feedback captures of each vertex's outputs, bounded: the stage's error plus one
// more fp32 rounding (the buffer stores floats).
std::vector<VertexTolerance> captured_bounds(const std::vector<Varyings<BoundedValue>>& varyings);

}  // namespace shadecheck::reference::detail
