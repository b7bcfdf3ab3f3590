// Tolerance: per-pixel, per-channel bounds on |backend colour - exact colour|, derived by
// propagating per-operation error bounds through the same equations the reference evaluates.
//
// Derivation (first-order forward error analysis; BoundedValue in bounded.h does the bookkeeping,
// tracking for each intermediate quantity its exact value, hence a magnitude bound |x| + e, and
// an absolute error bound e):
//  * Per-operation rules, as dEQP's builtin precision tests state them (FACTS): +, -, *
//    correctly rounded (0.5 ULP: relative u, u = 2^-24 fp32, 2^-11 fp16); division 2.5 ULP;
//    inversesqrt 2 ULP; normalize(x) = x * inversesqrt(dot(x, x)), where x's error is a sizeable
//    part of |x| each component's bound the smaller of those rules' and one on the normalisation
//    itself, finite wherever zero is outside x's errors (bounded.h); dot accepts every summation
//    order, so its rounding is bounded by gamma_n times the sum of |products|, not by one order;
//    max and clamp are exact (and 1-Lipschitz, so they pass errors through unchanged). mat4 * vec4
//    is four 4-term dots. One ULP of r is at most 2u|r|.
//  * Precision of each stage: the implementation's model (Exact: u = 0; Fp32; Fp16 with a floor
//    of 2^-14 per operation for flushed denormals) and, when the caller gives the shader's
//    declared precision, GLSL ES 1.00 section 4.5.2's minimum for it, whichever is looser. We read
//    "relative precision 2^-k" as dEQP does, as a format with k mantissa bits (1 ULP = 2^-k, so
//    u = 2^-(k+1)): highp u = 2^-17, range 2^62; mediump u = 2^-11, range 2^14 (exactly fp16, as
//    dEQP models mediump); lowp absolute 2^-8 (a floor of 2^-9 per operation), range 2. A
//    magnitude beyond a stage's range makes the bound infinite.
//  * Inputs: a host double uploaded with glUniform* is rounded to fp32 (u32 |x|) and, in a
//    stage coarser than fp32, rounded again to its format. Attributes are floats already; only a
//    coarser stage rounds them.
//  * Interpolation (arithmetic only: the reference's barycentrics are computed from the same
//    float window coordinates the backend rasterises, and coverage is identical): Mesa sets up
//    per attribute a plane for s/w and one for 1/w in fp32, anchored at the framebuffer origin,
//    evaluates both at the fragment and divides. plane_setup.h bounds each plane's evaluation
//    (E_a, E_q) from how the plane is made: it passes through a vertex's value up to a0's
//    roundings, so its gradients' errors count only times the fragment's distance from that
//    vertex, which keeps the bound small on the thin triangles whose coefficients are large;
//    the vertex values carry the backend's own 1/w, and its window positions' errors tilt the
//    plane. The value is then off by (E_a + |v| E_q) / (|1/w| - E_q) and the division's 2.5 ULP.
//    Vertex errors propagate with the perspective-correct weights: sum_k |b_k| e_k. Clipped
//    triangles add 4 u32 sum_k |b_k v_k| for the clipper's interpolation of new vertices. The
//    fragment stage then reads the varying in its format (one more rounding when that is
//    coarser than fp32).
//  * Framebuffer: RGBA32F stores fp32: 0.5 ULP, u32 (|v| + e).
// The breakdown re-runs the propagation with one error source at a time; to first order the
// total is their sum, so the largest names the dominant term.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "reference/bounded.h"
#include "reference/evaluate.h"

namespace shadecheck::reference {

enum class DeclaredPrecision { Highp, Mediump, Lowp };

struct StagePrecision {
  PrecisionModel model = PrecisionModel::Fp32;
  std::optional<DeclaredPrecision> declared;  // the shader's declared float precision, if known
};

struct ToleranceOptions {
  StagePrecision vertex;
  StagePrecision fragment;
};

// The same model in both stages, no declared precision.
ToleranceOptions tolerance_options(PrecisionModel model);

// A stage's per-operation bounds from its model and declared precision.
ArithmeticBounds stage_arithmetic(const StagePrecision& stage);

enum class ErrorSource { Inputs, VertexArithmetic, Interpolation, FragmentArithmetic, Framebuffer };
inline constexpr std::size_t kErrorSources = 5;
std::string_view to_string(ErrorSource source);

struct ToleranceBreakdown {
  std::array<glm::dvec4, kErrorSources> by_source{};  // each source alone, per channel
  ErrorSource dominant = ErrorSource::Framebuffer;
  std::string summary;  // one line a report can print
};

struct PixelTolerance {
  glm::dvec4 bound{0.0};  // per channel (RGBA): |backend - exact| <= bound
  ToleranceBreakdown breakdown;
};

struct ToleranceImage {
  int width = 0;
  int height = 0;
  RowOrder rows = RowOrder::BottomUp;
  std::vector<glm::dvec4> bound;   // per pixel, zero where nothing is drawn (the clear is exact)
  glm::dvec4 max_bound{0.0};       // over covered pixels, per channel
  glm::ivec2 worst_pixel{-1, -1};  // GL window coordinates of the largest bound (any channel),
                                   // for pixel_tolerance() to explain
  const glm::dvec4& at(int x, int y) const {
    const int row = rows == RowOrder::BottomUp ? y : height - 1 - y;
    return bound[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)];
  }
};

// Bounds for every pixel of `image`, an evaluation of the same scene, mesh and host matrices
// (any precision model: coverage and weights do not depend on it).
ToleranceImage tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                         const HostMatrices& host, const ReferenceImage& image,
                         const ToleranceOptions& options);
// The same into `out`, reusing its buffer from an earlier frame.
void tolerance(const scene::Scene& scene, const scene::Mesh& mesh, const HostMatrices& host,
               const ReferenceImage& image, const ToleranceOptions& options, ToleranceImage& out);

// Bounds on what each vertex leaves the vertex stage with, as transform feedback captures it
// (fp32): |captured - exact| <= bound, per component. Same derivation as the pixels'.
struct VertexTolerance {
  glm::dvec4 color{0.0};           // v_Color of per-vertex programs
  glm::dvec3 world_position{0.0};  // v_Position of per-fragment programs
  glm::dvec3 normal{0.0};          // v_Normal of per-fragment programs
};
std::vector<VertexTolerance> vertex_tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                                              const HostMatrices& host, const ReferenceImage& image,
                                              const ToleranceOptions& options);

// One pixel (GL window coordinates), with the breakdown by error source.
PixelTolerance pixel_tolerance(const scene::Scene& scene, const scene::Mesh& mesh,
                               const HostMatrices& host, const ReferenceImage& image,
                               const ToleranceOptions& options, int x, int y);

}  // namespace shadecheck::reference
