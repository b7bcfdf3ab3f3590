#include <unistd.h>

#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/colour.h"
#include "cli/commands.h"
#include "cli/file_jobs.h"
#include "cli/input_list.h"
#include "cli/inputs.h"
#include "cli/streamed_document.h"
#include "report/diagnostic_wire.h"
#include "report/render.h"
#include "validator/reflect.h"

namespace shadecheck::cli {

namespace {

struct ReflectArgs {
  std::vector<std::string> files;
  std::string stage;
  std::string format = "text";
  std::string colour = "auto";
  FileJobOptions jobs;
};

nlohmann::json variable_json(const validator::InterfaceVariable& v) {
  nlohmann::json j = {
      {"name", v.name},           {"storage", to_string(v.storage)}, {"type", v.type},
      {"precision", v.precision}, {"used", v.statically_used},       {"line", v.line}};
  if (v.location >= 0) j["location"] = v.location;
  if (!v.interpolation.empty()) j["interpolation"] = v.interpolation;
  return j;
}

nlohmann::json block_json(const validator::UniformBlock& b) {
  nlohmann::json members = nlohmann::json::array();
  for (const auto& m : b.members) {
    nlohmann::json member = {{"name", m.name}, {"type", m.type}, {"precision", m.precision}};
    if (m.offset >= 0) member["offset"] = m.offset;
    if (m.row_major) member["row_major"] = true;
    members.push_back(member);
  }
  nlohmann::json j = {{"name", b.name},     {"instance", b.instance},    {"layout", b.layout},
                      {"members", members}, {"used", b.statically_used}, {"line", b.line}};
  if (b.size >= 0) j["size"] = b.size;
  return j;
}

nlohmann::json shader_json(const validator::ShaderInterface& s) {
  nlohmann::json j = {{"file", s.path}, {"stage", to_string(s.stage)}};
  for (auto storage : {validator::Storage::Attribute, validator::Storage::Uniform,
                       validator::Storage::Varying, validator::Storage::Output}) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& v : s.variables) {
      if (v.storage == storage) list.push_back(variable_json(v));
    }
    j[std::string(to_string(storage)) + "s"] = list;
  }
  j["version"] = s.version;
  j["uniform_blocks"] = nlohmann::json::array();
  for (const auto& b : s.blocks) j["uniform_blocks"].push_back(block_json(b));
  return j;
}

nlohmann::json program_json(const validator::ShaderInterface& vs,
                            const validator::ShaderInterface& fs) {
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
    for (const char* kind : {"attributes", "uniforms", "varyings", "outputs"}) {
      for (const auto& v : s[kind]) {
        std::string extra;
        if (v.contains("location")) extra += fmt::format("  location {}", v["location"].get<int>());
        if (v.contains("interpolation")) extra += "  " + v["interpolation"].get<std::string>();
        std::cout << fmt::format("  {:<9} {:<8} {:<10} {}{}{}\n", v["storage"].get<std::string>(),
                                 v["precision"].get<std::string>(), v["type"].get<std::string>(),
                                 v["name"].get<std::string>(), extra,
                                 v["used"].get<bool>() ? "" : "  (unused)");
      }
    }
    for (const auto& b : s["uniform_blocks"]) {
      std::cout << fmt::format(
          "  block     {:<8} {}{}{}{}\n", b["layout"].get<std::string>(),
          b["name"].get<std::string>(),
          b["instance"].get<std::string>().empty() ? "" : " " + b["instance"].get<std::string>(),
          b.contains("size") ? fmt::format("  {} bytes", b["size"].get<int>()) : "",
          b["used"].get<bool>() ? "" : "  (unused)");
      for (const auto& m : b["members"]) {
        std::cout << fmt::format(
            "    {:<7} {:<8} {:<10} {}{}\n",
            m.contains("offset") ? std::to_string(m["offset"].get<int>()) : "-",
            m["precision"].get<std::string>(), m["type"].get<std::string>(),
            m["name"].get<std::string>(), m.contains("row_major") ? "  row_major" : "");
      }
    }
  }
  for (const auto& p : report["programs"]) {
    std::cout << "program " << p["vertex"].get<std::string>() << " + "
              << p["fragment"].get<std::string>() << "\n";
    for (const auto& v : p["variables"]) {
      std::string used;
      for (const auto& s : v["used_in"]) used += (used.empty() ? "" : ",") + s.get<std::string>();
      std::cout << fmt::format("  {:<9} {:<10} {:<24} used in: {}\n",
                               v["storage"].get<std::string>(), v["type"].get<std::string>(),
                               v["name"].get<std::string>(), used.empty() ? "-" : used);
    }
  }
}

// What runs in a worker: "S<i>" reflects the i-th file, "P<i>" the i-th program. The result is
// the JSON of the shader or program (empty when reflection failed), then the diagnostics; a
// program's own diagnostics are its shaders', already reported with them.
std::string reflect_job(const std::string& job, const std::vector<std::string>& files,
                        const std::vector<std::vector<std::string>>& programs,
                        const std::string& stage_name) {
  Diagnostics diags;
  const auto stage = validator::stage_from_name(stage_name);
  auto reflect = [&](const std::string& path) -> std::optional<validator::ShaderInterface> {
    auto source = validator::load_source(path, stage, diags);
    return source ? validator::reflect_shader(*source, diags) : std::nullopt;
  };
  const std::size_t index = std::stoul(job.substr(1));
  std::string json;
  if (job.front() == 'S' && is_host_file(files[index])) {
    // A JavaScript or HTML file: its shaders, and the programs their names pair them in.
    nlohmann::json found = {{"shaders", nlohmann::json::array()},
                            {"programs", nlohmann::json::array()}};
    if (auto file = load_shaders(files[index], stage, diags)) {
      std::vector<validator::ShaderInterface> shaders;
      std::vector<validator::SourceFile> reflected;
      std::vector<std::string> names;
      for (std::size_t i = 0; i < file->shaders.size(); ++i) {
        const auto& source = file->shaders[i];
        Diagnostics own;
        auto shader = validator::reflect_shader(source, own);
        validator::map_to_origin(source, own);
        diags.append(own);
        if (!shader) continue;
        found["shaders"].push_back(shader_json(*shader));
        shaders.push_back(std::move(*shader));
        reflected.push_back(source);
        names.push_back(file->names[i]);
      }
      for (const auto& [vertex, fragment] : host_programs(reflected, names).programs)
        found["programs"].push_back(program_json(shaders[vertex], shaders[fragment]));
    }
    return encode_result(dump_json(found, -1), diags);
  }
  if (job.front() == 'S') {
    if (auto shader = reflect(files[index])) json = dump_json(shader_json(*shader), -1);
  } else {
    auto vertex = reflect(programs[index][0]);
    auto fragment = reflect(programs[index][1]);
    if (vertex && fragment) json = dump_json(program_json(*vertex, *fragment), -1);
    diags = Diagnostics{};
  }
  return encode_result(json, diags);
}

int run_reflect(const ReflectArgs& args) {
  Diagnostics diags;
  bool input_error = false;
  InputList list(args.files, {});
  std::vector<std::string> files;
  while (auto path = list.next(diags)) files.push_back(*path);
  std::optional<validator::Stage> forced;
  if (!args.stage.empty()) forced = validator::stage_from_name(args.stage);
  std::vector<std::vector<std::string>> programs;
  for (auto& group : pair_paths(files, forced)) {
    if (group.size() == 2) programs.push_back(std::move(group));  // a lone shader is fine here
  }
  nlohmann::json report = {{"shaders", nlohmann::json::array()},
                           {"programs", nlohmann::json::array()}};
  std::size_t next = 0;
  const auto limits = worker_limits(args.jobs);
  isolation::run_jobs(
      [&]() -> std::optional<std::string> {
        const std::size_t i = next++;
        if (i < files.size()) return "S" + std::to_string(i);
        if (i < files.size() + programs.size()) return "P" + std::to_string(i - files.size());
        return std::nullopt;
      },
      [&](const std::string& job) { return reflect_job(job, files, programs, args.stage); },
      [&](const std::string& job, isolation::JobOutcome outcome) {
        auto decoded = outcome.status == isolation::JobStatus::Ok ? decode_result(outcome.payload)
                                                                  : std::nullopt;
        const std::size_t index = std::stoul(job.substr(1));
        if (!decoded) {
          // A program's files were reflected on their own first; only a shader's fault is new.
          if (job.front() == 'S')
            diags.add(isolation::fault_diagnostic(files[index], outcome, limits));
          return;
        }
        for (const auto& d : decoded->diagnostics.items())
          input_error = input_error || d.rule == "input";
        diags.append(decoded->diagnostics);
        if (job.front() == 'S' && is_host_file(files[index])) {
          const auto found = nlohmann::json::parse(decoded->text);
          for (const auto& shader : found["shaders"]) report["shaders"].push_back(shader);
          for (const auto& program : found["programs"]) report["programs"].push_back(program);
        } else if (!decoded->text.empty()) {
          report[job.front() == 'S' ? "shaders" : "programs"].push_back(
              nlohmann::json::parse(decoded->text));
        }
      },
      limits);
  if (args.format == "json")
    std::cout << dump_json(report, 2) << "\n";
  else
    print_text(report);
  render_text(diags, std::cerr, wants_colour(args.colour, STDERR_FILENO));
  if (input_error || list.input_error()) return kExitUsage;
  return diags.has_errors() ? kExitFindings : kExitOk;
}

}  // namespace

void add_reflect_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReflectArgs>();
  auto* cmd = app.add_subcommand("reflect", "Print the active interface of shaders and programs");
  cmd->add_option("files", args->files,
                  "Shader files (.vert, .frag), JavaScript, TypeScript or HTML files, "
                  "directories or @FILE lists")
      ->required();
  cmd->add_option("-S,--stage", args->stage, "Stage for every file: vert or frag")
      ->check(CLI::IsMember({"vert", "frag"}));
  cmd->add_option("--format", args->format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  add_colour_option(cmd, args->colour);
  add_file_job_options(cmd, args->jobs);
  cmd->callback([args, &exit_code] { exit_code = run_reflect(*args); });
}

}  // namespace shadecheck::cli
