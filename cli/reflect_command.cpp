#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/inputs.h"
#include "report/render.h"
#include "validator/reflect.h"

namespace shadecheck::cli {

namespace {

struct ReflectArgs {
  std::vector<std::string> files;
  std::string stage;
  std::string format = "text";
};

nlohmann::json variable_json(const validator::InterfaceVariable& v) {
  return {{"name", v.name}, {"storage", to_string(v.storage)}, {"type", v.type}, {"precision", v.precision},
          {"used", v.statically_used}, {"line", v.line}};
}

nlohmann::json shader_json(const validator::ShaderInterface& s) {
  nlohmann::json j = {{"file", s.path}, {"stage", to_string(s.stage)}};
  for (auto storage : {validator::Storage::Attribute, validator::Storage::Uniform, validator::Storage::Varying}) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& v : s.variables) {
      if (v.storage == storage) list.push_back(variable_json(v));
    }
    j[std::string(to_string(storage)) + "s"] = list;
  }
  return j;
}

nlohmann::json program_json(const validator::ShaderInterface& vs, const validator::ShaderInterface& fs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : validator::combine(vs, fs).variables) {
    nlohmann::json stages = nlohmann::json::array(), used = nlohmann::json::array();
    if (p.in_vertex) stages.push_back("vertex");
    if (p.in_fragment) stages.push_back("fragment");
    if (p.used_in_vertex) used.push_back("vertex");
    if (p.used_in_fragment) used.push_back("fragment");
    auto v = variable_json(p.variable);
    v.erase("used");
    v.erase("line");
    v["declared_in"] = stages;
    v["used_in"] = used;
    list.push_back(v);
  }
  return {{"vertex", vs.path}, {"fragment", fs.path}, {"variables", list}};
}

void print_text(const nlohmann::json& report) {
  for (const auto& s : report["shaders"]) {
    std::cout << s["file"].get<std::string>() << " (" << s["stage"].get<std::string>() << ")\n";
    for (const char* kind : {"attributes", "uniforms", "varyings"}) {
      for (const auto& v : s[kind]) {
        std::cout << fmt::format("  {:<9} {:<8} {:<10} {}{}\n", v["storage"].get<std::string>(),
                                 v["precision"].get<std::string>(), v["type"].get<std::string>(),
                                 v["name"].get<std::string>(), v["used"].get<bool>() ? "" : "  (unused)");
      }
    }
  }
  for (const auto& p : report["programs"]) {
    std::cout << "program " << p["vertex"].get<std::string>() << " + " << p["fragment"].get<std::string>() << "\n";
    for (const auto& v : p["variables"]) {
      std::string used;
      for (const auto& s : v["used_in"]) used += (used.empty() ? "" : ",") + s.get<std::string>();
      std::cout << fmt::format("  {:<9} {:<10} {:<24} used in: {}\n", v["storage"].get<std::string>(),
                               v["type"].get<std::string>(), v["name"].get<std::string>(), used.empty() ? "-" : used);
    }
  }
}

int run_reflect(const ReflectArgs& args) {
  Diagnostics diags;
  LoadedInputs inputs = load_inputs(args.files, args.stage, diags);
  std::vector<std::optional<validator::ShaderInterface>> interfaces;
  nlohmann::json report = {{"shaders", nlohmann::json::array()}, {"programs", nlohmann::json::array()}};
  for (const auto& source : inputs.sources) {
    interfaces.push_back(validator::reflect_shader(source, diags));
    if (interfaces.back()) report["shaders"].push_back(shader_json(*interfaces.back()));
  }
  Diagnostics pairing;  // reflect pairs what it can; a lone shader is fine here
  bool unpaired = false;
  for (const auto& pair : pair_programs(inputs.sources, pairing, unpaired)) {
    if (interfaces[pair.vertex] && interfaces[pair.fragment]) {
      report["programs"].push_back(program_json(*interfaces[pair.vertex], *interfaces[pair.fragment]));
    }
  }
  if (args.format == "json") std::cout << dump_json(report, 2) << "\n";
  else print_text(report);
  render_text(diags, std::cerr);
  if (inputs.input_error) return kExitUsage;
  return diags.has_errors() ? kExitFindings : kExitOk;
}

}  // namespace

void add_reflect_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReflectArgs>();
  auto* cmd = app.add_subcommand("reflect", "Print the active interface of shaders and programs");
  cmd->add_option("files", args->files, "Shader files (.vert, .frag)")->required();
  cmd->add_option("-S,--stage", args->stage, "Stage for every file: vert or frag")
      ->check(CLI::IsMember({"vert", "frag"}));
  cmd->add_option("--format", args->format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  cmd->callback([args, &exit_code] { exit_code = run_reflect(*args); });
}

}  // namespace shadecheck::cli
