// `shadecheck merge A.json B.json ... --json OUT`: the results of several `shadecheck check
// --json` runs (the shards of a CI job matrix) as one file, as if one check had run them all.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "cli/check_result_file.h"
#include "cli/commands.h"
#include "cli/counting.h"
#include "report/atomic_file.h"
#include "report/render.h"

namespace shadecheck::cli {

namespace {

using nlohmann::json;

struct MergeArgs {
  std::vector<std::string> files;
  std::string json_out;
};

// An unsharded check runs each backend over every scene in turn; merged results keep that order.
int backend_rank(const std::string& name) {
  static const std::vector<std::string> order = {"llvmpipe", "softpipe", "egl"};
  const auto it = std::find(order.begin(), order.end(), name);
  return static_cast<int>(it - order.begin());
}

std::string run_key(const json& r) {
  const std::string scene =
      r.contains("scene") && r["scene"].is_string() ? r["scene"].get<std::string>() : "";
  return r["backend"].get<std::string>() + "\x1f" + scene + "\x1f" +
         r["program"].get<std::string>();
}

// Keys a later check may add at the top level (for example "runs_on"): arrays are joined
// without repeats, anything else is taken from the first file that has it.
void merge_extra(json& merged, const json& input) {
  for (const auto& [key, value] : input.items()) {
    if (key == "results" || key == "summary" || key == "diagnostics" || key == "merged_from" ||
        key == "shard")
      continue;
    if (!merged.contains(key)) {
      merged[key] = value;
    } else if (merged[key].is_array() && value.is_array()) {
      for (const auto& v : value) {
        if (std::find(merged[key].begin(), merged[key].end(), v) == merged[key].end())
          merged[key].push_back(v);
      }
    }
  }
}

// What `check --shard K/N --json` records (check/shard.h); nullopt for an unsharded file.
struct ShardMark {
  std::size_t index = 0, count = 0;
  std::string set_digest;
  std::string backends;  // joined: the shards of one backend list form one set
};

std::optional<ShardMark> shard_mark(const json& j, const std::string& path, Diagnostics& diags) {
  if (!j.contains("shard")) return std::nullopt;
  const json& s = j["shard"];
  const bool shaped = s.is_object() && s.contains("index") && s["index"].is_number_unsigned() &&
                      s.contains("count") && s["count"].is_number_unsigned() &&
                      s.contains("set_digest") && s["set_digest"].is_string() &&
                      s.contains("backends") && s["backends"].is_array();
  if (!shaped || s["index"].get<std::size_t>() == 0 ||
      s["index"].get<std::size_t>() > s["count"].get<std::size_t>()) {
    diags.error(
        path, 0, 0, "input",
        "its \"shard\" is not the {index, count, set_digest, backends} `check --shard` writes");
    return std::nullopt;
  }
  ShardMark mark{s["index"].get<std::size_t>(), s["count"].get<std::size_t>(),
                 s["set_digest"].get<std::string>(), ""};
  for (const auto& b : s["backends"])
    mark.backends += (mark.backends.empty() ? "" : ",") + b.get<std::string>();
  return mark;
}

// Shards of one backend list must be one program set cut into N, each slice exactly once.
void check_shards(const std::vector<json>& inputs, const std::vector<std::string>& files,
                  Diagnostics& diags) {
  std::map<std::string, std::map<std::size_t, std::string>> slices;  // backends -> index -> file
  std::map<std::string, std::pair<ShardMark, std::string>>
      first;  // backends -> its first shard and file
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto mark = shard_mark(inputs[i], files[i], diags);
    if (!mark) continue;
    const std::string of = mark->backends.empty() ? "no backend" : mark->backends;
    const auto [it, fresh] = first.emplace(mark->backends, std::make_pair(*mark, files[i]));
    const ShardMark& seen = it->second.first;
    if (!fresh && seen.count != mark->count) {
      diags.error(
          files[i], 0, 0, "input",
          fmt::format(
              "is shard {}/{} but {} is shard {}/{} ({}): the shards of one check must all be cut "
              "into the same N",
              mark->index, mark->count, it->second.second, seen.index, seen.count, of));
      continue;
    }
    if (!fresh && seen.set_digest != mark->set_digest) {
      diags.error(
          files[i], 0, 0, "input",
          fmt::format(
              "shard {}/{} was cut from a different set of programs than {} ({}): run every shard "
              "on the same commit and directory",
              mark->index, mark->count, it->second.second, of));
      continue;
    }
    const auto [slot, added] = slices[mark->backends].emplace(mark->index, files[i]);
    if (!added) {
      diags.error(files[i], 0, 0, "input",
                  fmt::format("shard {}/{} ({}) is given twice: here and in {}", mark->index,
                              mark->count, of, slot->second));
    }
  }
  for (const auto& [backends, by_index] : slices) {
    const ShardMark& mark = first.at(backends).first;
    std::vector<std::string> missing, given;
    for (std::size_t k = 1; k <= mark.count; ++k) {
      (by_index.count(k) ? given : missing).push_back(fmt::format("{}/{}", k, mark.count));
    }
    if (missing.empty()) continue;
    diags.error(
        "", 0, 0, "input",
        fmt::format("{} {} ({}) {} missing: given {}; the merged result would leave programs out",
                    missing.size() == 1 ? "shard" : "shards", fmt::join(missing, ", "),
                    backends.empty() ? "no backend" : backends, missing.size() == 1 ? "is" : "are",
                    fmt::join(given, ", ")));
  }
}

int run_merge(const MergeArgs& args) {
  Diagnostics diags;
  std::vector<json> inputs;
  for (const auto& file : args.files) {
    if (auto j = read_check_result(file, diags)) inputs.push_back(std::move(*j));
  }
  check_shards(inputs, args.files, diags);
  if (diags.has_errors()) {
    render_text(diags, std::cerr);
    return kExitUsage;
  }

  json merged = json::object();
  std::vector<json> results;
  std::map<std::string, std::string> seen_in;  // run -> file it came from
  json diagnostics = json::array();
  std::set<std::string> seen_diagnostics;
  bool input_errors = false;
  double wall_seconds = 0.0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const json& in = inputs[i];
    for (const auto& r : in["results"]) {
      const auto [it, fresh] = seen_in.emplace(run_key(r), args.files[i]);
      if (!fresh) {
        // The same shard given twice, or shards that overlap: the counts would be wrong.
        diags.error(args.files[i], 0, 0, "input",
                    fmt::format("{} on {} is also in {}: each run must come from one file",
                                r["program"].get<std::string>(), r["backend"].get<std::string>(),
                                it->second));
        continue;
      }
      results.push_back(r);
    }
    // Scene problems found before running may be reported by every shard; keep one of each.
    for (const auto& d : in["diagnostics"]) {
      if (seen_diagnostics.insert(dump_json(d, -1)).second) diagnostics.push_back(d);
    }
    const json& s = in["summary"];
    if (s.contains("input_errors") && s["input_errors"].is_boolean())
      input_errors |= s["input_errors"].get<bool>();
    if (s.contains("wall_seconds") && s["wall_seconds"].is_number())
      wall_seconds += s["wall_seconds"].get<double>();
    merge_extra(merged, in);
  }
  if (diags.has_errors()) {
    render_text(diags, std::cerr);
    return kExitUsage;
  }

  std::stable_sort(results.begin(), results.end(), [](const json& a, const json& b) {
    // check orders scene files by file name (scene::find_scene_files), whatever their folder.
    auto key = [](const json& r) {
      const std::string scene = r.value("scene", std::string());
      return std::make_tuple(
          backend_rank(r["backend"].get<std::string>()), r["backend"].get<std::string>(),
          std::filesystem::path(scene).filename().string(), scene, r["program"].get<std::string>());
    };
    return key(a) < key(b);
  });
  const int runs = static_cast<int>(results.size());
  const int passed = static_cast<int>(std::count_if(
      results.begin(), results.end(), [](const json& r) { return r["verdict"] == "pass"; }));
  // A flaky run (check --retries) is reported and, as check counts it, not a failure.
  const int flaky = static_cast<int>(std::count_if(
      results.begin(), results.end(), [](const json& r) { return r["verdict"] == "flaky"; }));
  const int failed = runs - passed - flaky;
  // A suspicious run passed, with a finding (check/fidelity.h): counted as check counts it.
  const int suspicious =
      static_cast<int>(std::count_if(results.begin(), results.end(), [](const json& r) {
        return r.contains("suspicious") && r["suspicious"].is_object();
      }));
  merged["results"] = results;
  merged["summary"] = {{"runs", runs},
                       {"passed", passed},
                       {"failed", failed},
                       {"flaky", flaky},
                       {"suspicious", suspicious},
                       {"input_errors", input_errors},
                       // The machine time the shards spent, not the elapsed time of the matrix.
                       {"wall_seconds", wall_seconds}};
  merged["diagnostics"] = diagnostics;
  merged["merged_from"] = args.files;

  if (!write_file_atomically(args.json_out, dump_json(merged, 2) + "\n", diags)) {
    render_text(diags, std::cerr);
    return kExitUsage;
  }
  std::cerr << fmt::format("merged {} into {}: {}: {} passed, {} failed{}\n",
                           count_of(inputs.size(), "file"), args.json_out,
                           count_of(static_cast<std::size_t>(runs), "run"), passed, failed,
                           flaky > 0 ? fmt::format(", {} flaky", flaky) : "");
  // The exit status the one check over all the shards' programs would have had.
  if (input_errors) return kExitUsage;
  return failed > 0 ? kExitFindings : kExitOk;
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge", "Combine the results of several `check --json` runs (shards) into one");
  cmd->add_option("files", args->files, "Result files written by `shadecheck check --json`")
      ->required();
  cmd->add_option("--json", args->json_out, "Write the combined results to this file")->required();
  cmd->callback([args, &exit_code] { exit_code = run_merge(*args); });
}

}  // namespace shadecheck::cli
