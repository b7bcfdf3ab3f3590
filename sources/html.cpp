#include "sources/html.h"

#include <gumbo.h>

#include <memory>
#include <string>
#include <vector>

#include "sources/javascript.h"
#include "sources/stage.h"

namespace shadecheck::sources {

namespace {

std::string attribute(const GumboElement& element, const char* name) {
  const GumboAttribute* a = gumbo_get_attribute(&element.attributes, name);
  return a ? std::string(a->value) : std::string();
}

// The script's text as it stands in the page: script data is never entity-decoded, so its
// bytes are the host's, one for one.
bool script_text(const GumboElement& element, std::string_view host, std::size_t& begin,
                 std::size_t& end) {
  if (element.children.length != 1) return false;
  const auto* child = static_cast<const GumboNode*>(element.children.data[0]);
  if (child->type != GUMBO_NODE_TEXT && child->type != GUMBO_NODE_CDATA &&
      child->type != GUMBO_NODE_WHITESPACE)
    return false;
  const GumboStringPiece& piece = child->v.text.original_text;
  if (piece.data < host.data() || piece.data + piece.length > host.data() + host.size())
    return false;
  begin = static_cast<std::size_t>(piece.data - host.data());
  end = begin + piece.length;
  return true;
}

void take_shader_element(const GumboElement& element, std::optional<ShaderStage> type_stage,
                         std::string_view host, const HostLines& lines, Extraction& out) {
  std::size_t begin = 0, end = 0;
  if (!script_text(element, host, begin, end)) return;
  EmbeddedShader shader;
  MappedText mapped(lines, host);
  mapped.copy(begin, end - begin);
  shader.name = attribute(element, "id");
  // The element's start tag, or its text where the parser made the element without one.
  const char* tag = element.original_tag.data;
  const bool tag_in_host = tag != nullptr && tag >= host.data() && tag < host.data() + host.size();
  shader.start = lines.at(tag_in_host ? static_cast<std::size_t>(tag - host.data()) : begin);
  const std::string type = attribute(element, "type");
  if (type_stage) {
    shader.stage = type_stage;
    shader.stage_reason = "the script type " + type;
  } else if (auto by_name = stage_from_name(shader.name)) {
    shader.stage = by_name;
    shader.stage_reason = "the id " + shader.name;
  } else if (auto by_outputs = stage_from_outputs(mapped.text())) {
    shader.stage = by_outputs;
    shader.stage_reason = *by_outputs == ShaderStage::Vertex ? "its write to gl_Position"
                                                             : "its write to gl_FragColor";
  }
  shader.text = std::move(mapped.text());
  shader.map = std::move(mapped.map());
  out.shaders.push_back(std::move(shader));
}

struct OutputDeleter {
  void operator()(GumboOutput* output) const {
    gumbo_destroy_output(&kGumboDefaultOptions, output);
  }
};

}  // namespace

void extract_from_html(std::string_view host, const HostLines& lines, Extraction& out) {
  std::unique_ptr<GumboOutput, OutputDeleter> output(
      gumbo_parse_with_options(&kGumboDefaultOptions, host.data(), host.size()));
  if (!output) {
    out.problems.push_back({{1, 1}, "the page could not be parsed as HTML"});
    return;
  }
  // Depth first, in document order, without recursion: a page may nest deeply.
  std::vector<const GumboNode*> stack{output->root};
  while (!stack.empty()) {
    const GumboNode* node = stack.back();
    stack.pop_back();
    if (node->type != GUMBO_NODE_ELEMENT && node->type != GUMBO_NODE_TEMPLATE) continue;
    const GumboElement& element = node->v.element;
    if (element.tag == GUMBO_TAG_SCRIPT) {
      const std::string type = attribute(element, "type");
      std::size_t begin = 0, end = 0;
      if (auto shader_type = stage_from_script_type(type)) {
        take_shader_element(element, *shader_type, host, lines, out);
      } else if (is_javascript_type(type)) {
        if (!gumbo_get_attribute(&element.attributes, "src") &&
            script_text(element, host, begin, end))
          extract_from_script(host, begin, end, HostKind::JavaScript, lines, out);
      } else if (script_text(element, host, begin, end) &&
                 defines_main(host.substr(begin, end - begin))) {
        // A type no browser runs (type="notjs") keeps a shader out of the page's scripts.
        take_shader_element(element, std::nullopt, host, lines, out);
      }
      continue;
    }
    for (unsigned i = element.children.length; i > 0; --i) {
      stack.push_back(static_cast<const GumboNode*>(element.children.data[i - 1]));
    }
  }
}

}  // namespace shadecheck::sources
