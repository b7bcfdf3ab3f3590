#include "check/coverage_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include <fmt/format.h>

#include "check/compare.h"

namespace shadecheck::check {

namespace {

// The covered pixels of one image: how many, their centroid and bounding box.
struct Silhouette {
  std::size_t pixels = 0;
  double sum_x = 0, sum_y = 0;
  int min_x = INT32_MAX, min_y = INT32_MAX, max_x = -1, max_y = -1;
  void add(int x, int y) {
    ++pixels;
    sum_x += x;
    sum_y += y;
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
  double cx() const { return sum_x / static_cast<double>(pixels); }
  double cy() const { return sum_y / static_cast<double>(pixels); }
  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
};

std::string places(const std::vector<std::size_t>& pixels, std::size_t width) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(pixels.size(), 4);
  for (std::size_t i = 0; i < shown; ++i)
    out += fmt::format("{}({}, {})", i == 0 ? "" : ", ", pixels[i] % width, pixels[i] / width);
  if (pixels.size() > shown) out += ", ...";
  return out;
}

}  // namespace

std::string describe_coverage(const runner::FrameResult& frame, const FramePath& reference,
                              const std::vector<std::size_t>& mismatched) {
  const int width = reference.width(), height = reference.height();
  const auto w = static_cast<std::size_t>(width);
  const std::size_t pixels = w * static_cast<std::size_t>(height);
  const std::string generic = "the geometry the program draws is not the scene's";
  if (frame.width != width || frame.height != height || frame.rgba.size() < pixels * 4)
    return fmt::format("the backend's image is {}x{} where the scene's canvas is {}x{}",
                       frame.width, frame.height, width, height);
  const auto drawn = [&](std::size_t p) { return frame.rgba[p * 4 + 3] != kCoverageSentinelAlpha; };
  const auto covers = [&](std::size_t p) { return reference.winner(p) >= 0; };

  Silhouette backend, expected;
  std::map<std::uint32_t, std::size_t> face_pixels;  // per source triangle, the reference's pixels
  for (std::size_t p = 0; p < pixels; ++p) {
    const int x = static_cast<int>(p % w), y = static_cast<int>(p / w);
    if (drawn(p)) backend.add(x, y);
    if (covers(p)) {
      expected.add(x, y);
      ++face_pixels[reference.triangles()[static_cast<std::size_t>(reference.winner(p))].source];
    }
  }
  if (backend.pixels == 0)
    return fmt::format("the backend drew nothing, where the reference covers {} pixels",
                       expected.pixels);
  if (expected.pixels == 0)
    return fmt::format("the backend drew {} pixels, where the reference draws nothing",
                       backend.pixels);

  // Pixels next to the reference's silhouette: a neighbour's coverage differs from the pixel's.
  const auto on_edge = [&](std::size_t p) {
    const int x = static_cast<int>(p % w), y = static_cast<int>(p / w);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        if (covers(static_cast<std::size_t>(ny) * w + static_cast<std::size_t>(nx)) != covers(p))
          return true;
      }
    return false;
  };
  if (mismatched.size() <= 16 && std::all_of(mismatched.begin(), mismatched.end(), on_edge))
    return fmt::format(
        "{} on the silhouette's edge, at {}: the backend's edge is within a pixel of the scene's "
        "there, but further than the derived error of the window positions allows",
        mismatched.size() == 1 ? "one pixel" : fmt::format("{} pixels", mismatched.size()),
        places(mismatched, w));

  // Faces the backend left out: most of a source triangle's pixels missing.
  std::map<std::uint32_t, std::size_t> face_missing;
  std::size_t missing = 0;
  for (const std::size_t p : mismatched)
    if (covers(p)) {
      ++missing;
      ++face_missing[reference.triangles()[static_cast<std::size_t>(reference.winner(p))].source];
    }
  std::vector<std::uint32_t> dropped;
  std::size_t dropped_pixels = 0;
  for (const auto& [face, n] : face_missing)
    if (n >= 8 && n * 10 >= face_pixels[face] * 9) {
      dropped.push_back(face);
      dropped_pixels += n;
    }
  if (!dropped.empty() && dropped_pixels * 10 >= mismatched.size() * 8) {
    std::string list;
    for (std::size_t i = 0; i < dropped.size() && i < 6; ++i)
      list += fmt::format("{}{}", i == 0 ? "" : ", ", dropped[i]);
    if (dropped.size() > 6) list += ", ...";
    return fmt::format(
        "{} {} of the mesh (in index order) {} missing from the backend's image, {} pixels of the "
        "reference's: {}",
        dropped.size() == 1 ? "triangle" : "triangles", list, dropped.size() == 1 ? "is" : "are",
        dropped_pixels, generic);
  }

  // A silhouette moved or resized as a whole.
  const double dx = backend.cx() - expected.cx(), dy = backend.cy() - expected.cy();
  const double sx = static_cast<double>(backend.width()) / expected.width();
  const double sy = static_cast<double>(backend.height()) / expected.height();
  std::string shape;
  if (std::fabs(sx - 1.0) > 0.01 || std::fabs(sy - 1.0) > 0.01)
    shape = fmt::format("the silhouette is {:.3f} times the scene's wide and {:.3f} times as high",
                        sx, sy);
  // A centroid over thousands of pixels moves measurably with a shift of a twentieth of a pixel.
  if (std::hypot(dx, dy) >= 0.05 && expected.pixels >= 400)
    shape += fmt::format("{}its centre is shifted by ({:+.2f}, {:+.2f}) pixels",
                         shape.empty() ? "" : ", and ", dx, dy);
  if (!shape.empty()) return fmt::format("{}: {}", shape, generic);
  return fmt::format(
      "{} missing from the backend's image and {} drawn outside the reference's, around {}: {}",
      missing, mismatched.size() - missing, places(mismatched, w), generic);
}

}  // namespace shadecheck::check
