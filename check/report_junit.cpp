#include "check/report_junit.h"

#include <map>

#include <fmt/format.h>

#include "check/fidelity.h"
#include "check/port_run.h"
#include "report/render.h"
#include "report/utf8.h"

namespace shadecheck::check {

namespace {

// The document is UTF-8 and XML 1.0 allows no control characters but tab, LF and CR, even
// escaped, nor U+FFFE and U+FFFF: bytes that are not UTF-8 become \xNN (as in every other
// format), the others '?'.
std::string xml_escape(std::string_view raw) {
  const std::string s = escape_invalid_utf8(raw);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (s.compare(i, 3, "\xEF\xBF\xBE") == 0 || s.compare(i, 3, "\xEF\xBF\xBF") == 0) {
      out += '?';
      i += 2;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += '?';
        else
          out += c;
    }
  }
  return out;
}

std::string diagnostics_text(const Diagnostics& diags) {
  std::string text;
  render_each(diags.items(),
              [&](const Diagnostic& d, std::size_t) { text += format_diagnostic(d) + "\n"; });
  return text;
}

double run_seconds(const ProgramRun& run) {
  return (run.backend_first_frame_ms + run.backend_frame_ms + run.reference_ms + run.compare_ms) /
         1000.0;
}

// "shaders/LightedCube.scene.toml" -> "LightedCube": the program name a scene would have given.
std::string program_of_scene_file(const std::string& file) {
  std::string name = std::filesystem::path(file).filename().string();
  const std::string suffix = ".scene.toml";
  if (name.size() > suffix.size() && name.ends_with(suffix))
    name.resize(name.size() - suffix.size());
  return name.empty() ? "shadecheck" : name;
}

// "llvmpipe", or with `check --port` "llvmpipe glsl330 port": each port run is its own case.
std::string case_name(const ProgramRun& run) {
  if (!run.port) return std::string(runner::to_string(run.backend));
  return fmt::format("{} {} port", runner::to_string(run.backend),
                     validator::to_string(run.port->target));
}

std::string run_case(const ProgramRun& run) {
  std::string xml =
      fmt::format("    <testcase classname=\"{}\" name=\"{}\" file=\"{}\" time=\"{:.3f}\"",
                  xml_escape(run.program), xml_escape(case_name(run)), xml_escape(run.scene_file),
                  run_seconds(run));
  const bool failed = is_failure(run.judgement.verdict);
  // A pass with a suspicious finding says so, in properties a CI can read and in its output.
  const std::string suspicious = failed ? "" : suspicious_summary(run);
  // A flaky run passes as a case (check/retries.h) and says so, with every try's verdict.
  const bool flaky = run.judgement.verdict == Verdict::Flaky;
  if (!failed && run.diagnostics.empty() && !run.port && suspicious.empty() && !flaky)
    return xml + "/>\n";
  xml += ">\n";
  // The port's figures against the original travel with the case, passing or not.
  const std::string port_line = run.port ? port_summary(run) + "\n" : "";
  if (run.port || !suspicious.empty() || flaky) xml += "      <properties>\n";
  if (flaky) xml += "        <property name=\"flaky\" value=\"true\"/>\n";
  if (run.port) {
    xml += fmt::format("        <property name=\"port\" value=\"{}\"/>\n",
                       validator::to_string(run.port->target));
    if (run.port->vs_original) {
      xml += fmt::format(
          "        <property name=\"port_vs_original_max_abs_error\" value=\"{:.3e}\"/>\n"
          "        <property name=\"port_vs_original_beyond_bound\" value=\"{}\"/>\n",
          run.port->vs_original->max_abs(),
          run.port->vs_original->beyond_bound + run.port->vs_original->coverage_mismatches);
    }
  }
  if (!suspicious.empty()) {
    xml += fmt::format(
        "        <property name=\"suspicious\" value=\"true\"/>\n"
        "        <property name=\"fidelity_bound_factor\" value=\"{:.3g}\"/>\n"
        "        <property name=\"fidelity_pixels_beyond_bound\" value=\"{}\"/>\n",
        run.fidelity->bound_factor, run.fidelity->pixels_beyond_bound);
  }
  if (run.port || !suspicious.empty() || flaky) xml += "      </properties>\n";
  if (failed) {
    const auto& c = run.comparison;
    const std::string details = fmt::format(
        "{}\npixels compared {}, out of tolerance {}, coverage mismatches {}, max abs error "
        "{:.3e}\n{}",
        run.judgement.reason, c.pixels_compared, c.pixels.beyond_bound, c.coverage_mismatches,
        c.pixels.max_abs_error(), port_line);
    xml += fmt::format("      <failure type=\"{}\" message=\"{}\">{}</failure>\n",
                       xml_escape(to_string(run.judgement.verdict)),
                       xml_escape(run.judgement.reason.empty() ? to_string(run.judgement.verdict)
                                                               : run.judgement.reason),
                       xml_escape(details));
  }
  if (!run.diagnostics.empty() || (!failed && (run.port || !suspicious.empty() || flaky))) {
    const std::string suspicious_line =
        (suspicious.empty() ? "" : "suspicious: " + suspicious + "\n") +
        (flaky ? run.judgement.reason + "\n" : "");
    xml += fmt::format("      <system-out>{}</system-out>\n",
                       xml_escape((failed ? "" : port_line + suspicious_line) +
                                  diagnostics_text(run.diagnostics)));
  }
  return xml + "    </testcase>\n";
}

}  // namespace

std::string junit_xml(const CheckResult& result) {
  // Errors found before running, by file, in the order they came.
  std::vector<std::string> input_files;
  std::map<std::string, Diagnostics> input_errors;
  for (const auto& d : result.diagnostics.items()) {
    if (d.severity != Severity::Error) continue;
    if (!input_errors.contains(d.file)) input_files.push_back(d.file);
    input_errors[d.file].add(d);
  }
  int failures = 0;
  double seconds = 0.0;
  std::string cases;
  for (const auto& run : result.runs) {
    failures += is_failure(run.judgement.verdict) ? 1 : 0;
    seconds += run_seconds(run);
    cases += run_case(run);
  }
  for (const auto& file : input_files) {
    const Diagnostics& diags = input_errors[file];
    const Diagnostic& first = diags.items().front();
    cases += fmt::format(
        "    <testcase classname=\"{}\" name=\"input\" file=\"{}\" time=\"0.000\">\n"
        "      <error type=\"{}\" message=\"{}\">{}</error>\n"
        "    </testcase>\n",
        xml_escape(program_of_scene_file(file)), xml_escape(file), xml_escape(first.rule),
        xml_escape(first.message), xml_escape(diagnostics_text(diags)));
  }
  const int tests = static_cast<int>(result.runs.size() + input_files.size());
  const int errors = static_cast<int>(input_files.size());
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format(
      "<testsuites name=\"shadecheck check\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
      "time=\"{:.3f}\">\n",
      tests, failures, errors, result.wall_seconds);
  xml += fmt::format(
      "  <testsuite name=\"shadecheck check\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
      "skipped=\"0\" time=\"{:.3f}\">\n",
      tests, failures, errors, seconds);
  xml += cases;
  if (!result.diagnostics.empty()) {
    xml += fmt::format("    <system-err>{}</system-err>\n",
                       xml_escape(diagnostics_text(result.diagnostics)));
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace shadecheck::check
