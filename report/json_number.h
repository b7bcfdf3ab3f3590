// Figures in the JSON reports. JSON has no infinity or NaN, and a report must still say that a
// bound was infinite or an error NaN: such figures are written as the strings "inf", "-inf" and
// "nan", in every report the toolkit writes (check, extremes, tradeoff), and read back the same.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace shadecheck::report {

inline nlohmann::json json_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

// The inverse of json_number: a number, or one of its three strings (anything else is NaN).
inline double read_json_number(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j == "inf") return INFINITY;
  if (j == "-inf") return -INFINITY;
  return NAN;
}

}  // namespace shadecheck::report
