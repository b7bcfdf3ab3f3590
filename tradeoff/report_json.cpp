// The sweep as JSON, and back.
#include <cmath>

#include "report/json_number.h"
#include "tradeoff/report.h"

namespace shadecheck::tradeoff {

namespace {

using nlohmann::json;

using report::json_number;
using report::read_json_number;

json spirv_opt(ProgramForm form) {
  if (form == ProgramForm::Source) return nullptr;
  return form == ProgramForm::PortedO ? "on" : "off";
}

json point_json(const Point& p) {
  const Configuration& c = p.config;
  json j = {
      {"study", c.study},
      {"program", c.program},
      {"scene", c.scene_file},
      {"evaluation", evaluation_name(c.evaluation)},
      {"precision", c.precision},
      {"backend", to_string(c.backend)},
      {"geometry", geometry_name(c.geometry)},
      {"divisions", c.geometry == scene::Shape::Sphere ? json(c.divisions) : json(nullptr)},
      {"canvas", c.canvas},
      {"program_form", c.form == ProgramForm::Source ? "source" : "ported"},
      {"spirv_opt", spirv_opt(c.form)},
      {"measured", p.measured},
      {"vertices", p.vertices},
      {"triangles", p.triangles},
  };
  if (!p.measured) {
    j["failure"] = p.failure;
    return j;
  }
  j["mean_abs_error"] = json_number(p.error.mean_abs);
  j["max_abs_error"] = json_number(p.error.max_abs);
  j["p99_abs_error"] = json_number(p.error.p99_abs);
  j["share_over_one_step"] = json_number(p.error.share_over_one_step);
  j["max_8bit_steps"] = json_number(p.error.max_abs * 255.0);
  j["pixels_compared"] = p.error.compared;
  j["coverage_mismatches"] = p.error.coverage_mismatches;
  j["ms_per_frame"] = json_number(p.timing.median_ms);
  j["ms_spread"] = json_number(p.timing.spread_ms);
  j["ms_min"] = json_number(p.timing.min_ms);
  j["ms_first_frame"] = json_number(p.timing.first_frame_ms);
  j["cpu_ms_per_frame"] = json_number(p.timing.cpu_median_ms);
  j["cpu_ms_spread"] = json_number(p.timing.cpu_spread_ms);
  j["frames_timed"] = p.timing.frames;
  j["fragments"] = p.fragments;
  j["verdict"] = p.verdict.empty() ? json(nullptr) : json(p.verdict);
  j["on_front"] = p.on_front;
  return j;
}

json fit_json(const SlopeFit& f) {
  return {{"study", f.series.study},
          {"evaluation", evaluation_name(f.series.evaluation)},
          {"precision", f.series.precision},
          {"backend", to_string(f.series.backend)},
          {"canvas", f.series.canvas},
          {"program_form", f.series.form == ProgramForm::Source ? "source" : "ported"},
          {"metric", to_string(f.metric)},
          {"slope", json_number(f.slope)},
          {"intercept", json_number(f.intercept)},
          {"r2", json_number(f.r2)},
          {"points", f.points},
          {"first_below_one_step",
           f.first_below_one_step > 0 ? json(f.first_below_one_step) : json(nullptr)}};
}

json stage_json(const runner::StagePrecision& s) {
  return {{"lowp_mantissa_bits", s.lowp_mantissa_bits},
          {"mediump_mantissa_bits", s.mediump_mantissa_bits},
          {"highp_mantissa_bits", s.highp_mantissa_bits}};
}

template <class E, class Names>
std::optional<E> enum_from(const json& j, const char* key, Names&& names) {
  if (!j.contains(key) || !j[key].is_string()) return std::nullopt;
  return names(j[key].get<std::string>());
}

}  // namespace

json sweep_json(const SweepResult& result) {
  json doc;
  doc["machine"] = result.machine;
  doc["wall_seconds"] = result.wall_seconds;
  doc["drawing_seconds"] = result.drawing_seconds;
  doc["measuring_seconds"] = result.measuring_seconds;
  json backends = json::array();
  for (const auto& b : result.backends) {
    backends.push_back({{"backend", to_string(b.backend)},
                        {"renderer", b.info.renderer},
                        {"version", b.info.version},
                        {"fragment", stage_json(b.info.fragment)}});
  }
  doc["backends"] = backends;
  json points = json::array();
  for (const auto& p : result.points) points.push_back(point_json(p));
  doc["points"] = points;
  json fits = json::array();
  for (ErrorMetric m : {ErrorMetric::Max, ErrorMetric::P99, ErrorMetric::Mean})
    for (const auto& f : fit_slopes(result.points, m)) fits.push_back(fit_json(f));
  doc["fits"] = fits;
  return doc;
}

std::optional<std::vector<Point>> points_from_json(const json& doc, std::string& why_not) {
  if (!doc.is_object() || !doc.contains("points") || !doc["points"].is_array()) {
    why_not = "it has no \"points\" array (is it the JSON of shadecheck tradeoff?)";
    return std::nullopt;
  }
  std::vector<Point> points;
  std::size_t index = 0;
  for (const auto& j : doc["points"]) {
    const auto bad = [&](const char* field) {
      why_not = "point " + std::to_string(index) + " has no valid \"" + field + "\"";
      return std::nullopt;
    };
    if (!j.is_object()) return bad("object");
    Point p;
    Configuration& c = p.config;
    const auto backend = enum_from<SweepBackend>(j, "backend", sweep_backend_from_string);
    if (!backend) return bad("backend");
    c.backend = *backend;
    for (const char* key : {"study", "program", "evaluation", "precision", "geometry"})
      if (!j.contains(key) || !j[key].is_string()) return bad(key);
    c.study = j["study"];
    c.program = j["program"];
    c.scene_file = j.value("scene", "");
    c.precision = j["precision"];
    c.evaluation = j["evaluation"] == "per-fragment" ? scene::Evaluation::PerFragment
                                                     : scene::Evaluation::PerVertex;
    c.geometry = j["geometry"] == "sphere" ? scene::Shape::Sphere
                 : j["geometry"] == "mesh" ? scene::Shape::Mesh
                                           : scene::Shape::Cube;
    c.divisions = j.contains("divisions") && j["divisions"].is_number_integer()
                      ? j["divisions"].get<int>()
                      : 0;
    if (!j.contains("canvas") || !j["canvas"].is_number_integer()) return bad("canvas");
    c.canvas = j["canvas"];
    const json opt = j.value("spirv_opt", json(nullptr));
    c.form = opt.is_null() ? ProgramForm::Source
             : opt == "on" ? ProgramForm::PortedO
                           : ProgramForm::PortedO0;
    p.measured = j.value("measured", false);
    p.failure = j.value("failure", "");
    p.vertices = j.value("vertices", std::size_t{0});
    p.triangles = j.value("triangles", std::size_t{0});
    if (p.measured) {
      for (const char* key : {"mean_abs_error", "max_abs_error", "p99_abs_error", "ms_per_frame"})
        if (!j.contains(key)) return bad(key);
      p.error.mean_abs = read_json_number(j["mean_abs_error"]);
      p.error.max_abs = read_json_number(j["max_abs_error"]);
      p.error.p99_abs = read_json_number(j["p99_abs_error"]);
      p.error.share_over_one_step = read_json_number(j.value("share_over_one_step", json(0.0)));
      p.error.compared = j.value("pixels_compared", std::size_t{0});
      p.error.coverage_mismatches = j.value("coverage_mismatches", std::size_t{0});
      p.timing.median_ms = read_json_number(j["ms_per_frame"]);
      p.timing.spread_ms = read_json_number(j.value("ms_spread", json(0.0)));
      p.timing.first_frame_ms = read_json_number(j.value("ms_first_frame", json(0.0)));
      p.timing.min_ms = read_json_number(j.value("ms_min", json(0.0)));
      p.timing.cpu_median_ms = read_json_number(j.value("cpu_ms_per_frame", json(0.0)));
      p.timing.cpu_spread_ms = read_json_number(j.value("cpu_ms_spread", json(0.0)));
      p.timing.frames = j.value("frames_timed", std::size_t{0});
      p.fragments = j.value("fragments", std::size_t{0});
      const json verdict = j.value("verdict", json(nullptr));
      p.verdict = verdict.is_string() ? verdict.get<std::string>() : "";
      p.on_front = j.value("on_front", false);
    }
    points.push_back(std::move(p));
    ++index;
  }
  return points;
}

}  // namespace shadecheck::tradeoff
