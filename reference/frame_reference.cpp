#include "reference/frame_reference.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

#include "fastpath/batch.h"
#include "fastpath/thread_team.h"
#include "reference/propagation.h"
#include "reference/stage_inputs.h"
#include "reference/stages.h"
#include "reference/triangle_weights.h"

namespace shadecheck::reference {

using detail::attribute;
using detail::interpolate;
using detail::upload;

// The non-template part: the exact stages and the bounds, which every model pair shares.
struct FrameReference::Stages {
  virtual ~Stages() = default;
  virtual void prepare_model(const scene::Scene& scene, const scene::Mesh& mesh,
                             const HostMatrices& host) = 0;
  virtual void row(const Rasterizer& raster, int y, RowAnswers& out) const = 0;
  // After `bounds`: what the batched per-fragment runs read of the program.
  virtual void prepare_batches() = 0;

  const scene::Scene* scene = nullptr;
  const scene::Mesh* mesh = nullptr;
  std::uint64_t frame = 0;  // unique to each prepare(): the key of the threads' gathered triangles
  detail::Program<double> exact_fragment;
  std::vector<detail::Varyings<double>> exact_varyings;
  std::optional<detail::Propagation> bounds;
};

namespace {

// Propagation reads coverage from an image only in pixel(); FrameReference calls bound_at().
const ReferenceImage kNoImage{};

glm::dvec4 position_of(const scene::Mesh& mesh, std::size_t i) {
  return {glm::dvec3(mesh.positions[i]), 1.0};
}
glm::dvec4 normal_of(const scene::Mesh& mesh, std::size_t i) {
  return {glm::dvec3(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0F)), 1.0};
}

template <class TF, class TV>
detail::Varyings<TF> fragment_inputs(bool per_fragment, bool textured, const FragmentWeights& w,
                                     const detail::Varyings<TV>& a, const detail::Varyings<TV>& b,
                                     const detail::Varyings<TV>& c) {
  detail::Varyings<TF> in;
  in.color = interpolate<TF>(w.source, a.color, b.color, c.color);
  if (per_fragment) {
    in.world_position =
        interpolate<TF>(w.source, a.world_position, b.world_position, c.world_position);
    in.normal = interpolate<TF>(w.source, a.normal, b.normal, c.normal);
  }
  if (textured) in.tex_coord = interpolate<TF>(w.source, a.tex_coord, b.tex_coord, c.tex_coord);
  return in;
}

// How a per-vertex program's modelled colour is formed from the interpolated value: Mesa
// interpolates in fp32 (or the Exact model in double), the fragment stage reads the value in its
// own type (fp16: one more rounding), and RGBA32F stores it.
enum class ColourRounding { Double, Float, FloatThenHalf };

// What a per-vertex program's fragments read of their triangle, per channel, per source vertex.
struct VertexColours {
  std::array<std::array<double, 3>, 4> exact{};
  std::array<std::array<double, 3>, 4> model{};  // the interpolation's operands, widened exactly
};

// What a per-fragment program's batched fragments read of the program: its switches, and its
// light's uniforms in each model as doubles (each exactly that model's value).
struct LightValues {
  double color[3]{}, direction[3]{}, position[3]{}, ambient[3]{};
};
struct PerFragmentProgram {
  bool point_light = false, clamp_cosine = true, has_ambient = false, normalize_normal = true;
  ColourRounding model_kind = ColourRounding::Double;
  LightValues exact, model, bounded_error;       // the bounded uniforms' values are the exact ones
  const ArithmeticBounds* arithmetic = nullptr;  // the bounded uniforms' and varyings'
};
// ... and of a triangle: its source vertices' varyings (v_Color, v_Position, v_Normal), exact and
// as the model interpolates them (in I, widened exactly).
struct FragmentVertices {
  static constexpr std::size_t kComponents = 10;
  double exact[3][kComponents]{}, model[3][kComponents]{};
};

// The batched fragments (fastpath/batch.h).
#define SHADECHECK_BATCH_KERNEL "reference/fragment_batches.inc"
#include "fastpath/batch_kernel.inc"

// A run of fragments of one triangle, x in [x0, x1) of row y, for a program whose fragment stage
// passes v_Color through: ModelStages::row's per-fragment arithmetic, eight fragments at a time.
using batched::per_vertex_run;
// The same for a per-fragment program whose normalize is GLSL's.
using batched::per_fragment_run;

// The one light's uniforms and the ambient light's as doubles.
template <class T>
LightValues light_values(const Lighting<T>& lighting, double (*part)(const T&)) {
  LightValues v;
  const LightUniforms<T>& u = lighting.lights.front();
  const Vec3<T>* from[4] = {&u.color, &u.direction, &u.position, &lighting.terms.ambient};
  double* to[4] = {v.color, v.direction, v.position, v.ambient};
  for (std::size_t i = 0; i < 4; ++i) {
    to[i][0] = part(from[i]->x);
    to[i][1] = part(from[i]->y);
    to[i][2] = part(from[i]->z);
  }
  return v;
}

// The model's stages in its number types: TV for the vertex stage, TF for the fragment stage
// (evaluate.cpp's evaluate_in, one pixel at a time).
template <class TV, class TF>
struct ModelStages final : FrameReference::Stages {
  detail::Program<TF> fragment;
  std::vector<detail::Varyings<TV>> varyings;

  void prepare_model(const scene::Scene& s, const scene::Mesh& m,
                     const HostMatrices& host) override {
    const auto vp = detail::program<TV>(s, host, [](double x) { return upload<TV>(x); });
    varyings.resize(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      varyings[i] = detail::vertex_stage(
          vp, attribute<TV>(position_of(m, i)), attribute<TV>(normal_of(m, i)),
          attribute<TV>(detail::base_color_of(s, m, i)), attribute<TV>(detail::tex_coord_of(m, i)));
    fragment = detail::program<TF>(s, host, [](double x) { return upload<TF>(x); });
  }

  void prepare_batches() override {
    // The batches carry the chapter's model: one light, diffuse and ambient, GLSL's normalize.
    // The robust normalize branches per value, and the terms beyond the chapter's (a texture's
    // fetch among them) take what the lanes lack (lighting.h's CarriesEveryTerm): those programs
    // go one fragment at a time.
    const Lighting<double>& exact_lighting = exact_fragment.lighting;
    const SurfaceTerms<double>& terms = exact_lighting.terms;
    batch_fragments = exact_fragment.per_fragment && !exact_fragment.robust_normalize &&
                      !terms.robust_normalize && exact_lighting.lights.size() == 1 &&
                      !exact_lighting.lights.front().attenuated &&
                      exact_lighting.lights.front().kind != scene::LightKind::Spot &&
                      terms.specular == scene::Specular::None && !terms.has_emissive &&
                      exact_fragment.texture == nullptr;
    if (!batch_fragments) return;
    const auto& l = exact_lighting.lights.front();
    batched.point_light = l.kind != scene::LightKind::Directional;
    batched.clamp_cosine = terms.clamp_cosine;
    batched.has_ambient = terms.has_ambient;
    batched.normalize_normal = exact_fragment.normalize_interpolated_normal;
    batched.model_kind = kRounding;
    batched.exact = light_values<double>(exact_lighting, [](const double& x) { return x; });
    batched.model = light_values<TF>(fragment.lighting, [](const TF& x) { return as_double(x); });
    batched.bounded_error = light_values<BoundedValue>(
        bounds->fragment_program().lighting, [](const BoundedValue& x) { return x.error(); });
    batched.arithmetic = bounds->fragment_arithmetic();
  }

  void row(const Rasterizer& raster, int y, RowAnswers& out) const override {
    const std::int32_t* winners = raster.winners();
    const auto& triangles = raster.triangles();
    const std::size_t width = static_cast<std::size_t>(raster.options().width);
    out.resize(width);
    const std::size_t first_hit = static_cast<std::size_t>(y) * width;
    std::uint8_t* covered = out.covered();
    // A row crosses few triangles, each in a run of pixels, and the next row mostly the same
    // ones: what a fragment reads of its triangle is gathered once a frame by each thread that
    // meets it (up to kGatheredTriangles triangles; past that, once per run), and a per-vertex
    // program's run goes in batches.
    Gathered& g = gathered_here();
    if (g.frame != frame) {
      g.frame = frame;
      g.slot.assign(triangles.size() <= kGatheredTriangles ? triangles.size() : 0, -1);
      g.triangles.clear();
      g.triangles.reserve(g.slot.size());
    }
    const Triangle* tp = nullptr;
    std::int32_t current = -1;
    const double cy = y + 0.5;
    // Outside the pixels the draw reached, nothing is drawn.
    const auto [first, last] = raster.written(y);
    const std::size_t reached_end = first < last ? static_cast<std::size_t>(last) : 0;
    std::size_t x = first < last ? static_cast<std::size_t>(first) : width;
    std::fill(covered, covered + x, 0);
    std::fill(covered + reached_end, covered + width, 0);
    while (x < reached_end) {
      const std::int32_t hit = winners[first_hit + x];
      std::size_t end = x + 1;
      while (end < reached_end && winners[first_hit + end] == hit) ++end;
      std::fill(covered + x, covered + end, hit >= 0 ? 1 : 0);
      if (hit >= 0) {
        if (hit != current) {
          current = hit;
          const auto h = static_cast<std::size_t>(hit);
          if (h < g.slot.size()) {
            if (g.slot[h] < 0) {
              g.slot[h] = static_cast<std::int32_t>(g.triangles.size());
              gather(triangles[h], g.triangles.emplace_back());
            }
            tp = &g.triangles[static_cast<std::size_t>(g.slot[h])];
          } else {
            gather(triangles[h], g.scratch);
            tp = &g.scratch;
          }
        }
        const Triangle& t = *tp;
        if (batch_fragments) {
          per_fragment_run(batched, t.weights, t.vertices, *bounds, t.bounded, y,
                           static_cast<int>(x), static_cast<int>(end), out);
        } else if (exact_fragment.per_fragment) {
          const bool textured = exact_fragment.texture != nullptr;
          for (std::size_t px = x; px < end; ++px) {
            const double cx = static_cast<double>(px) + 0.5;
            const FragmentWeights w = t.weights.at(cx, cy);
            const glm::dvec4 exact = to_dvec4(detail::fragment_stage(
                exact_fragment, fragment_inputs<double>(true, textured, w, *t.exact_v[0],
                                                        *t.exact_v[1], *t.exact_v[2])));
            const glm::dvec4 modeled = stored(detail::fragment_stage(
                fragment, fragment_inputs<TF>(true, textured, w, *t.model_v[0], *t.model_v[1],
                                              *t.model_v[2])));
            out.set(px, exact, modeled, bounds->bound_at(t.bounded, w));
          }
        } else {
          per_vertex_run(t.weights, t.colours, kRounding, *bounds, t.bounded, y,
                         static_cast<int>(x), static_cast<int>(end), out);
        }
      }
      x = end;
    }
  }

 private:
  // interpolate<TF>'s arithmetic type: Mesa interpolates in fp32, Exact in double.
  using I = std::conditional_t<std::is_same_v<TF, double>, double, float>;
  static constexpr ColourRounding kRounding = std::is_same_v<TF, double> ? ColourRounding::Double
                                              : std::is_same_v<TF, Half>
                                                  ? ColourRounding::FloatThenHalf
                                                  : ColourRounding::Float;

  struct Triangle {
    detail::TriangleWeights weights;
    const detail::Varyings<double>* exact_v[3] = {};
    const detail::Varyings<TV>* model_v[3] = {};
    VertexColours colours;
    FragmentVertices vertices;  // for batched per-fragment runs
    detail::Propagation::TriangleVaryings bounded;
  };
  bool batch_fragments = false;
  PerFragmentProgram batched;

  // One thread's gathered triangles of one frame (reserved for all: a gathered one does not move),
  // and the one a larger mesh's run gathers into (a Triangle is 1.6 KB of zeroed arrays: made
  // once a thread, not once a row).
  static constexpr std::size_t kGatheredTriangles = 4096;
  struct Gathered {
    std::uint64_t frame = 0;
    std::vector<std::int32_t> slot;  // per triangle, its index in `triangles`, or -1
    std::vector<Triangle> triangles;
    Triangle scratch;
  };
  static Gathered& gathered_here() {
    thread_local Gathered g;
    return g;
  }

  void gather(const RasterTriangle& tri, Triangle& t) const {
    t.weights.gather(tri);
    const std::size_t first = 3 * static_cast<std::size_t>(tri.source);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& e = *(t.exact_v[k] = &exact_varyings[mesh->indices[first + k]]);
      const auto& m = *(t.model_v[k] = &varyings[mesh->indices[first + k]]);
      const double ev[4] = {e.color.x, e.color.y, e.color.z, e.color.w};
      const TV mv[4] = {m.color.x, m.color.y, m.color.z, m.color.w};
      for (std::size_t c = 0; c < 4; ++c) {
        t.colours.exact[c][k] = ev[c];
        t.colours.model[c][k] = static_cast<double>(static_cast<I>(as_double(mv[c])));
      }
      if (batch_fragments) {
        const double exact[FragmentVertices::kComponents] = {
            e.color.x,          e.color.y,          e.color.z,  e.color.w,  e.world_position.x,
            e.world_position.y, e.world_position.z, e.normal.x, e.normal.y, e.normal.z};
        const TV model[FragmentVertices::kComponents] = {
            m.color.x,          m.color.y,          m.color.z,  m.color.w,  m.world_position.x,
            m.world_position.y, m.world_position.z, m.normal.x, m.normal.y, m.normal.z};
        for (std::size_t j = 0; j < FragmentVertices::kComponents; ++j) {
          t.vertices.exact[k][j] = exact[j];
          t.vertices.model[k][j] = static_cast<double>(static_cast<I>(as_double(model[j])));
        }
      }
    }
    bounds->gather(tri, t.bounded);
  }

  // The model's colour as the RGBA32F framebuffer stores it.
  static glm::dvec4 stored(const Vec4<TF>& c) {
    const glm::dvec4 d = to_dvec4(c);
    if constexpr (std::is_same_v<TF, double>)
      return d;
    else
      return {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z),
              static_cast<float>(d.w)};
  }
};

template <class TV>
std::unique_ptr<FrameReference::Stages> stages_for_fragment(PrecisionModel fragment) {
  switch (fragment) {
    case PrecisionModel::Exact:
      return std::make_unique<ModelStages<TV, double>>();
    case PrecisionModel::Fp32:
      return std::make_unique<ModelStages<TV, float>>();
    case PrecisionModel::Fp16:
      return std::make_unique<ModelStages<TV, Half>>();
  }
  return nullptr;
}

std::unique_ptr<FrameReference::Stages> stages_for(PrecisionModel vertex, PrecisionModel fragment) {
  switch (vertex) {
    case PrecisionModel::Exact:
      return stages_for_fragment<double>(fragment);
    case PrecisionModel::Fp32:
      return stages_for_fragment<float>(fragment);
    case PrecisionModel::Fp16:
      return stages_for_fragment<Half>(fragment);
  }
  return nullptr;
}

}  // namespace

FrameReference::FrameReference() : raster_(RasterizerOptions{}) {}
FrameReference::~FrameReference() = default;

void FrameReference::prepare(const scene::Scene& scene, const scene::Mesh& mesh,
                             const HostMatrices& host, const FrameSetup& setup) {
  width_ = scene.width;
  height_ = scene.height;
  clear_color_ = scene.clear_color;
  stages_ = stages_for(setup.vertex_model, setup.fragment_model);
  Stages& s = *stages_;
  static std::atomic<std::uint64_t> frames{0};
  s.frame = frames.fetch_add(1, std::memory_order_relaxed) + 1;
  s.scene = &scene;
  s.mesh = &mesh;

  // The bounds' propagation depends on nothing the rest of the set-up makes: with a team, it
  // runs on a second thread while this one does the rest.
  const auto propagate = [&] {
    s.bounds.emplace(scene, mesh, host, kNoImage, setup.tolerance, detail::SourceMask::all());
  };
  const auto rest = [&] {
    // gl_Position in fp32 whatever the model (evaluate.h), so one rasterisation serves all three.
    const Mat4<float> mvp = to_mat4<float>(host.mvp());
    std::vector<glm::vec4> clip(mesh.positions.size());
    std::vector<glm::vec4>& clip_errors = position_bounds_;
    clip_errors.resize(mesh.positions.size());
    const auto vp = detail::program<double>(scene, host, [](double x) { return x; });
    s.exact_varyings.resize(mesh.positions.size());
    exact_vertices_.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec4<float> position = attribute<float>(position_of(mesh, i));
      const Vec4<float> c = mvp * position;
      clip[i] = glm::vec4(c.x, c.y, c.z, c.w);
      clip_errors[i] = clip_position_error(mvp, position);
      const auto& v = s.exact_varyings[i] = detail::vertex_stage(
          vp, attribute<double>(position_of(mesh, i)), attribute<double>(normal_of(mesh, i)),
          attribute<double>(detail::base_color_of(scene, mesh, i)),
          attribute<double>(detail::tex_coord_of(mesh, i)));
      exact_vertices_[i] = {glm::dvec4(clip[i]), to_dvec4(v.color), to_dvec3(v.world_position),
                            to_dvec3(v.normal)};
    }
    s.exact_fragment = detail::program<double>(scene, host, [](double x) { return x; });
    s.prepare_model(scene, mesh, host);

    RasterizerOptions ro = setup.raster;
    ro.width = scene.width;
    ro.height = scene.height;
    raster_.reset(ro);
    if (setup.defer_coverage)
      raster_.add_triangles(clip, mesh.indices, clip_errors);
    else
      raster_.draw(clip, mesh.indices, 1U, clip_errors);
  };
  if (setup.team != nullptr && setup.team->size() > 1) {
    setup.team->run(2, [&](unsigned share) { share == 0 ? rest() : propagate(); });
  } else {
    rest();
    propagate();
  }
  vertex_bounds_ = detail::captured_bounds(s.bounds->varyings());
  s.prepare_batches();
}

void FrameReference::row(int y, RowAnswers& out) const { stages_->row(raster_, y, out); }

}  // namespace shadecheck::reference
