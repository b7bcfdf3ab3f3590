// [texture]: the base colour's texture, made by the host (a checkerboard or a gradient) or read
// from a PNG file, and how it is sampled.
#include <array>
#include <cmath>
#include <variant>

#include <fmt/format.h>

#include "scene/scene_tables.h"
#include "scene/texture_file.h"

namespace shadecheck::scene::detail {

namespace {

// A [0, 1] RGBA colour as the host writes it into an 8-bit texel.
void to_bytes(const glm::dvec4& colour, std::uint8_t (&out)[4]) {
  for (int c = 0; c < 4; ++c) out[c] = static_cast<std::uint8_t>(std::lround(colour[c] * 255.0));
}

std::optional<glm::dvec4> read_colour(TableReader& table, std::string_view key, glm::dvec4 value) {
  if (const auto colour = table.vec4(key, Need::Optional)) {
    check_color(table, key, std::array{colour->r, colour->g, colour->b, colour->a});
    return *colour;
  }
  return table.has(key) ? std::nullopt : std::optional(value);
}

std::optional<int> read_side(TableReader& table, std::string_view key) {
  const auto side = table.integer(key, Need::Optional);
  if (!side) return table.has(key) ? std::nullopt : std::optional(64);
  if (*side >= 1 && *side <= kMaxTextureSide) return static_cast<int>(*side);
  table.error(key, "scene-out-of-range",
              fmt::format("must be in 1..{}, got {}", kMaxTextureSide, *side));
  return std::nullopt;
}

void read_file_texture(TableReader& table, Texture& texture) {
  for (std::string_view key : {"width", "height", "squares", "first_color", "second_color"})
    table.inapplicable(key, "a texture read from a file has the file's size and colours");
  bool flip_y = true;
  if (const auto flip = table.boolean("flip_y", Need::Optional)) flip_y = *flip;
  const auto name = table.string("file", Need::Required);
  if (!name) return;
  if (name->empty()) {
    table.error("file", "scene-invalid-value", "expected a PNG file name, got an empty string");
    return;
  }
  texture.file = (table.context().directory / *name).lexically_normal();
  auto read = read_png_texture(texture.file, flip_y);
  if (auto* problem = std::get_if<std::string>(&read)) {
    table.error("file", "scene-texture-file", fmt::format("texture file '{}' {}", *name, *problem));
    return;
  }
  texture.image = std::make_shared<const TextureImage>(std::move(std::get<TextureImage>(read)));
}

void read_generated_texture(TableReader& table, Texture& texture) {
  table.inapplicable("file", "only source = \"file\" reads a file");
  table.inapplicable("flip_y", "only a texture read from a file is flipped on upload");
  const auto width = read_side(table, "width");
  const auto height = read_side(table, "height");
  const auto first = read_colour(table, "first_color", glm::dvec4(1.0));
  const auto second = read_colour(table, "second_color", glm::dvec4(0.0, 0.0, 0.0, 1.0));
  int squares = 8;
  if (texture.source == Texture::Source::Gradient) {
    table.inapplicable("squares", "only a checkerboard has squares");
  } else if (const auto n = table.integer("squares", Need::Optional)) {
    if (*n >= 1 && *n <= kMaxTextureSide && width && height && *n <= std::min(*width, *height))
      squares = static_cast<int>(*n);
    else
      table.error("squares", "scene-out-of-range",
                  fmt::format("must be in 1..{} (the texture's smaller side), got {}",
                              width && height ? std::min(*width, *height) : kMaxTextureSide, *n));
  }
  if (!width || !height || !first || !second) return;
  std::uint8_t a[4], b[4];
  to_bytes(*first, a);
  to_bytes(*second, b);
  texture.image = std::make_shared<const TextureImage>(
      texture.source == Texture::Source::Gradient
          ? gradient_texture(*width, *height, a, b)
          : checkerboard_texture(*width, *height, squares, a, b));
}

}  // namespace

void read_texture(TableReader& table, Scene& scene) {
  Texture& texture = scene.texture.emplace();
  static constexpr std::array<std::string_view, 3> kSources{"checkerboard", "gradient", "file"};
  if (const auto source = table.choice("source", Need::Required, kSources))
    texture.source = static_cast<Texture::Source>(*source);
  else
    return;  // which keys apply depends on the source
  if (texture.source == Texture::Source::File)
    read_file_texture(table, texture);
  else
    read_generated_texture(table, texture);
  static constexpr std::array<std::string_view, 2> kFilters{"nearest", "linear"};
  if (const auto filter = table.choice("filter", Need::Optional, kFilters))
    texture.filter = static_cast<TextureFilter>(*filter);
  static constexpr std::array<std::string_view, 3> kWraps{"clamp", "repeat", "mirrored-repeat"};
  if (const auto wrap = table.choice("wrap_s", Need::Optional, kWraps))
    texture.wrap_s = static_cast<TextureWrap>(*wrap);
  if (const auto wrap = table.choice("wrap_t", Need::Optional, kWraps))
    texture.wrap_t = static_cast<TextureWrap>(*wrap);
  if (const auto unit = table.integer("unit", Need::Optional)) {
    // GL ES 2.0 guarantees 8 texture image units to a fragment shader.
    if (*unit >= 0 && *unit <= 7)
      texture.unit = static_cast<int>(*unit);
    else
      table.error("unit", "scene-out-of-range", fmt::format("must be in 0..7, got {}", *unit));
  }
  if (const auto scale = table.number("coordinate_scale", Need::Optional)) {
    if (std::fabs(*scale) <= 1e7 && *scale != 0.0)
      texture.coordinate_scale = *scale;
    else
      table.error("coordinate_scale", "scene-out-of-range",
                  fmt::format("must be non-zero and in -1e7..1e7, got {}", format_number(*scale)));
  }
}

void check_texture_terms(const toml::table& document, const Scene& scene, const ReadContext& ctx) {
  const bool textured = scene.base_color_source == BaseColorSource::Texture;
  const toml::node* table = document.get("texture");
  if (textured && table == nullptr) {
    ctx.error(location_of(document["material"]["source"].node()->source()), "scene-missing-field",
              "material.source: \"texture\" needs a [texture] table");
    return;
  }
  if (!textured) {
    if (table != nullptr)
      ctx.error(location_of(table->source()), "scene-inapplicable-key",
                "texture: the base colour is not a texture ([material] source = \"texture\")");
    return;
  }
  // The texture is read per fragment: a per-vertex program has no texel to light at a vertex.
  if (scene.model.evaluation != Evaluation::PerFragment) {
    if (const toml::node* evaluation = document["lighting"]["evaluation"].node())
      ctx.error(location_of(evaluation->source()), "scene-invalid-value",
                "lighting.evaluation: a texture's base colour is lit per fragment "
                "(\"per-fragment\")");
  }
  const auto& mesh = scene.geometry.file_mesh;
  if (scene.geometry.shape == Shape::Mesh && mesh && mesh->tex_coords.empty()) {
    if (const toml::node* file = document["geometry"]["file"].node())
      ctx.error(location_of(file->source()), "scene-mesh-file",
                fmt::format("mesh file '{}' has no texture coordinates, which the texture is read "
                            "at",
                            scene.geometry.file.filename().string()));
  }
}

}  // namespace shadecheck::scene::detail
