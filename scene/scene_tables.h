// The tables of a scene file (docs/scene-format.md): their keys, which are required, and the
// function that reads each into the Scene. Internal to the scene reader.
#pragma once

#include <span>
#include <string_view>

#include "scene/scene.h"
#include "scene/table_reader.h"

namespace shadecheck::scene::detail {

struct TableSpec {
  std::string_view name;
  bool required = false;
  // Every key the table may hold; empty for open tables, whose keys the scene names.
  std::span<const std::string_view> keys;
  bool open = false;
  void (*read)(TableReader& table, Scene& scene) = nullptr;
  // An array of tables ([[lights]]): `read` runs once per table, in the file's order.
  bool array = false;
  std::size_t max_entries = 0;  // for an array: how many tables it may hold
};

// In reading order: [geometry] before [material], [light] before [ambient], and so on.
std::span<const TableSpec> table_specs();

void read_program(TableReader& table, Scene& scene);
void read_geometry(TableReader& table, Scene& scene);
void read_material(TableReader& table, Scene& scene);
void read_light(TableReader& table, Scene& scene);
void read_lights_entry(TableReader& table, Scene& scene);  // one table of [[lights]]
void read_ambient(TableReader& table, Scene& scene);
void read_model(TableReader& table, Scene& scene);
void read_view(TableReader& table, Scene& scene);
void read_projection(TableReader& table, Scene& scene);
void read_canvas(TableReader& table, Scene& scene);
void read_rasterization(TableReader& table, Scene& scene);
void read_lighting(TableReader& table, Scene& scene);
void read_animation(TableReader& table, Scene& scene);
void read_bindings(TableReader& table, Scene& scene);
void read_provenance(TableReader& table, Scene& scene);
void read_mesh(TableReader& table, Scene& scene);      // extreme_tables.cpp
void read_uniforms(TableReader& table, Scene& scene);  // extreme_tables.cpp
void read_texture(TableReader& table, Scene& scene);   // texture_tables.cpp

// Once every table is read: the terms [material] and [lighting] give must agree (a shininess
// needs a specular term), and a scene has [light] or [[lights]], not both (light_tables.cpp).
void check_lighting_terms(const toml::table& document, const Scene& scene, const ReadContext& ctx);

// Once every table is read: a texture base colour and a [texture] table go together, the
// texture is lit per fragment, and the mesh has texture coordinates (texture_tables.cpp).
void check_texture_terms(const toml::table& document, const Scene& scene, const ReadContext& ctx);

// Once every table is read without error: each value the host uploads must be finite as a float
// (upload_tables.cpp).
void check_uploaded_values(const toml::table& document, const Scene& scene, const ReadContext& ctx);

// A uniform as GL names its active parts: identifiers joined by '.', each with an optional
// array index, "u_Lights[1].color"; "[]" stands for every element (binding_tables.cpp).
bool is_uniform_name(std::string_view name);

// Colour components must lie in 0..1, as the chapter's colours do and a framebuffer stores them.
void check_color(TableReader& table, std::string_view key, std::span<const double> components);

}  // namespace shadecheck::scene::detail
