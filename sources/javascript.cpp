#include "sources/javascript.h"

#include <fmt/format.h>
#include <tree_sitter/api.h>

#include <memory>
#include <string>
#include <vector>

#include "sources/stage.h"

extern "C" const TSLanguage* tree_sitter_javascript();
extern "C" const TSLanguage* tree_sitter_typescript();
extern "C" const TSLanguage* tree_sitter_tsx();

namespace shadecheck::sources {

namespace {

struct ParserDeleter {
  void operator()(TSParser* p) const { ts_parser_delete(p); }
};
struct TreeDeleter {
  void operator()(TSTree* t) const { ts_tree_delete(t); }
};

std::string_view type_of(TSNode node) { return ts_node_type(node); }

TSNode field(TSNode node, std::string_view name) {
  return ts_node_child_by_field_name(node, name.data(), static_cast<std::uint32_t>(name.size()));
}

// A tree-sitter node inside host[base, ...): its bytes and positions in the host.
class Script {
 public:
  Script(std::string_view host, std::size_t base, const HostLines& lines, Extraction& out)
      : host_(host), base_(base), lines_(lines), out_(out) {}

  std::size_t begin(TSNode n) const { return base_ + ts_node_start_byte(n); }
  std::size_t end(TSNode n) const { return base_ + ts_node_end_byte(n); }
  std::string_view text(TSNode n) const { return host_.substr(begin(n), end(n) - begin(n)); }
  HostPosition position(TSNode n) const { return lines_.at(begin(n)); }

  void visit(TSNode root);

 private:
  bool is_literal(TSNode n) const;
  bool has_substitution(TSNode n) const;
  void take(TSNode candidate, const std::vector<TSNode>& pieces, std::string_view separator_node,
            std::size_t separator_at);
  void skip(TSNode culprit, std::string reason);
  std::optional<Marker> marker_before(TSNode n) const;
  std::string binding_name(TSNode n, std::optional<ShaderStage>& argument_stage) const;
  bool looks_like_glsl(TSNode candidate, const std::vector<TSNode>& literal_pieces) const;
  void handle_concatenation(TSNode n, std::vector<TSNode>& stack);
  bool handle_join(TSNode n);

  std::string_view host_;
  std::size_t base_;
  const HostLines& lines_;
  Extraction& out_;
};

bool Script::has_substitution(TSNode n) const {
  for (std::uint32_t i = 0; i < ts_node_child_count(n); ++i) {
    if (type_of(ts_node_child(n, i)) == "template_substitution") return true;
  }
  return false;
}

// A string literal, or a template literal whose value needs no code run: no ${}.
bool Script::is_literal(TSNode n) const {
  const auto type = type_of(n);
  if (type != "string" && type != "template_string") return false;
  return !ts_node_has_error(n) && end(n) - begin(n) >= 2 &&
         !(type == "template_string" && has_substitution(n));
}

std::optional<Marker> Script::marker_before(TSNode n) const {
  for (TSNode node = n; !ts_node_is_null(node); node = ts_node_parent(node)) {
    for (TSNode prev = ts_node_prev_sibling(node); !ts_node_is_null(prev);
         prev = ts_node_prev_sibling(prev)) {
      if (type_of(prev) == "comment") {
        if (auto marker = parse_marker(text(prev))) return marker;
        continue;
      }
      if (ts_node_is_named(prev)) break;  // punctuation ('=', ':', '(') is passed over
    }
    const TSNode parent = ts_node_parent(node);
    if (ts_node_is_null(parent)) break;
    const auto type = type_of(parent);
    // A marker is the literal's own, or its statement's: never one of an earlier statement.
    if (type == "program" || type == "statement_block" || type == "class_body") break;
  }
  return std::nullopt;
}

std::string unquoted(std::string_view s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'' || s.front() == '`'))
    return std::string(s.substr(1, s.size() - 2));
  return std::string(s);
}

std::string Script::binding_name(TSNode n, std::optional<ShaderStage>& argument_stage) const {
  TSNode node = n;
  TSNode parent = ts_node_parent(node);
  while (!ts_node_is_null(parent)) {
    const auto type = type_of(parent);
    if (type == "parenthesized_expression" || type == "as_expression" ||
        type == "satisfies_expression" || type == "non_null_expression" ||
        type == "type_assertion") {
      node = parent;
      parent = ts_node_parent(node);
      continue;
    }
    break;
  }
  if (ts_node_is_null(parent)) return {};
  const auto type = type_of(parent);
  if (type == "variable_declarator") return std::string(text(field(parent, "name")));
  if (type == "assignment_expression" || type == "augmented_assignment_expression") {
    const TSNode left = field(parent, "left");
    if (type_of(left) == "member_expression") return std::string(text(field(left, "property")));
    if (type_of(left) == "subscript_expression") return unquoted(text(field(left, "index")));
    return std::string(text(left));
  }
  if (type == "pair") return unquoted(text(field(parent, "key")));
  if (type == "field_definition" || type == "public_field_definition") {
    TSNode name = field(parent, "property");
    if (ts_node_is_null(name)) name = field(parent, "name");
    return ts_node_is_null(name) ? std::string() : std::string(text(name));
  }
  if (type == "arguments") {
    // createShader(gl, gl.VERTEX_SHADER, '...'): the stage stands beside the source.
    for (std::uint32_t i = 0; i < ts_node_named_child_count(parent); ++i) {
      const TSNode arg = ts_node_named_child(parent, i);
      const auto last =
          type_of(arg) == "member_expression" ? text(field(arg, "property")) : text(arg);
      if (last == "VERTEX_SHADER") argument_stage = ShaderStage::Vertex;
      if (last == "FRAGMENT_SHADER") argument_stage = ShaderStage::Fragment;
    }
    return {};
  }
  if (type == "return_statement") {
    for (TSNode up = ts_node_parent(parent); !ts_node_is_null(up); up = ts_node_parent(up)) {
      const auto t = type_of(up);
      if (t == "function_declaration" || t == "method_definition" || t == "function_expression" ||
          t == "generator_function_declaration") {
        const TSNode name = field(up, "name");
        return ts_node_is_null(name) ? std::string() : std::string(text(name));
      }
      if (t == "program" || t == "class_body") break;
    }
  }
  return {};
}

bool Script::looks_like_glsl(TSNode candidate, const std::vector<TSNode>& literal_pieces) const {
  if (marker_before(candidate)) return true;
  for (const TSNode piece : literal_pieces) {
    if (defines_main(text(piece))) return true;
  }
  return false;
}

void Script::take(TSNode candidate, const std::vector<TSNode>& pieces,
                  std::string_view separator_node, std::size_t separator_at) {
  MappedText mapped(lines_, host_);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (i > 0 && !separator_node.empty()) {
      // The separator of a join(), its bytes mapped to where it is written.
      MappedText sep(lines_, host_);
      decode_literal(separator_at + 1, separator_at + separator_node.size() - 1, false, sep);
      mapped.put(sep.text(), separator_at);
    }
    const bool template_literal = type_of(pieces[i]) == "template_string";
    decode_literal(begin(pieces[i]) + 1, end(pieces[i]) - 1, template_literal, mapped);
  }
  const auto marker = marker_before(candidate);
  const bool tagged = type_of(candidate) == "call_expression" &&
                      text(field(candidate, "function")).ends_with("glsl");
  if (!marker && !tagged && !defines_main(mapped.text())) return;
  EmbeddedShader shader;
  std::optional<ShaderStage> argument_stage;
  shader.name = binding_name(candidate, argument_stage);
  shader.start = position(candidate);
  if (marker && marker->stage) {
    shader.stage = marker->stage;
    shader.stage_reason = "the marker comment";
  } else if (auto by_name = stage_from_name(shader.name)) {
    shader.stage = by_name;
    shader.stage_reason = "the name " + shader.name;
  } else if (argument_stage) {
    shader.stage = argument_stage;
    shader.stage_reason = "the argument beside it";
  } else if (auto by_outputs = stage_from_outputs(mapped.text())) {
    shader.stage = by_outputs;
    shader.stage_reason = *by_outputs == ShaderStage::Vertex ? "its write to gl_Position"
                                                             : "its write to gl_FragColor";
  }
  shader.text = std::move(mapped.text());
  shader.map = std::move(mapped.map());
  out_.shaders.push_back(std::move(shader));
}

void Script::skip(TSNode culprit, std::string reason) {
  out_.skipped.push_back({position(culprit), std::move(reason)});
}

// The leaves of a chain of '+' (through parentheses), in order, without recursion: a
// concatenation of thousands of strings is an ordinary thing to meet.
std::vector<TSNode> concatenation_leaves(TSNode n) {
  std::vector<TSNode> leaves, stack{n};
  while (!stack.empty()) {
    const TSNode node = stack.back();
    stack.pop_back();
    const auto type = type_of(node);
    if (type == "binary_expression" && type_of(field(node, "operator")) == "+") {
      stack.push_back(field(node, "right"));
      stack.push_back(field(node, "left"));
    } else if (type == "parenthesized_expression" && ts_node_named_child_count(node) == 1) {
      stack.push_back(ts_node_named_child(node, 0));
    } else {
      leaves.push_back(node);
    }
  }
  return leaves;
}

void Script::handle_concatenation(TSNode n, std::vector<TSNode>& stack) {
  const auto leaves = concatenation_leaves(n);
  std::vector<TSNode> literals;
  const TSNode* runtime = nullptr;
  bool any_string = false;
  for (const TSNode& leaf : leaves) {
    const auto type = type_of(leaf);
    if (type == "string" || type == "template_string") any_string = true;
    if (is_literal(leaf)) {
      literals.push_back(leaf);
    } else if (!runtime) {
      runtime = &leaf;
    }
  }
  if (!runtime) {
    take(n, literals, {}, 0);
    return;
  }
  if (any_string && looks_like_glsl(n, literals)) {
    skip(*runtime, std::string("a concatenation with `") +
                       std::string(text(*runtime).substr(0, 40)) +
                       "`, whose value is known only when the code runs");
  }
  for (auto it = leaves.rbegin(); it != leaves.rend(); ++it) {
    if (!is_literal(*it)) stack.push_back(*it);
  }
}

// [ 'line', 'line' ].join('\n'): the array's strings with the separator between them.
bool Script::handle_join(TSNode n) {
  const TSNode function = field(n, "function");
  if (type_of(function) != "member_expression" || text(field(function, "property")) != "join")
    return false;
  const TSNode array = field(function, "object");
  const TSNode arguments = field(n, "arguments");
  if (type_of(array) != "array" || type_of(arguments) != "arguments") return false;
  std::vector<TSNode> pieces;
  for (std::uint32_t i = 0; i < ts_node_named_child_count(array); ++i) {
    const TSNode element = ts_node_named_child(array, i);
    if (type_of(element) == "comment") continue;
    if (!is_literal(element)) return false;
    pieces.push_back(element);
  }
  std::string_view separator = "','";
  std::size_t separator_at = begin(array);
  if (ts_node_named_child_count(arguments) == 1 && is_literal(ts_node_named_child(arguments, 0)) &&
      type_of(ts_node_named_child(arguments, 0)) == "string") {
    separator = text(ts_node_named_child(arguments, 0));
    separator_at = begin(ts_node_named_child(arguments, 0));
  } else if (ts_node_named_child_count(arguments) != 0) {
    return false;
  }
  // join() with no argument puts commas between: no shader is written that way.
  if (separator == "','") return false;
  take(n, pieces, separator, separator_at);
  return true;
}

void Script::visit(TSNode root) {
  std::vector<TSNode> stack{root};
  while (!stack.empty()) {
    const TSNode n = stack.back();
    stack.pop_back();
    const auto type = type_of(n);
    // The first part that does not parse is said; the rest of a broken file would repeat it.
    if (type == "ERROR" && out_.problems.empty()) {
      out_.problems.push_back(
          {position(n), "the script does not parse here; a shader in this part may be missed"});
    }
    if (type == "string" || (type == "template_string" && !has_substitution(n))) {
      if (is_literal(n)) take(n, {n}, {}, 0);
      continue;
    }
    if (type == "template_string") {
      // Tagged or marked, or with main in its text: a shader whose text is made at run time.
      std::vector<TSNode> none;
      const TSNode parent = ts_node_parent(n);
      const bool tagged = !ts_node_is_null(parent) && type_of(parent) == "call_expression" &&
                          text(field(parent, "function")).ends_with("glsl");
      if (tagged || looks_like_glsl(n, {n})) {
        TSNode substitution = n;
        for (std::uint32_t i = 0; i < ts_node_child_count(n); ++i) {
          if (type_of(ts_node_child(n, i)) == "template_substitution") {
            substitution = ts_node_child(n, i);
            break;
          }
        }
        skip(substitution,
             "a template literal with ${} substitutions, whose text is known only when the code "
             "runs");
      }
    } else if (type == "binary_expression" && type_of(field(n, "operator")) == "+") {
      const auto leaves = concatenation_leaves(n);
      bool any_string = false;
      for (const TSNode& leaf : leaves)
        any_string = any_string || type_of(leaf) == "string" || type_of(leaf) == "template_string";
      if (any_string) {
        handle_concatenation(n, stack);
        continue;
      }
    } else if (type == "call_expression") {
      const TSNode arguments = field(n, "arguments");
      if (type_of(arguments) == "template_string" && is_literal(arguments) &&
          text(field(n, "function")).ends_with("glsl")) {
        take(n, {arguments}, {}, 0);
        continue;
      }
      if (handle_join(n)) continue;
    }
    for (std::uint32_t i = ts_node_child_count(n); i > 0; --i) {
      stack.push_back(ts_node_child(n, i - 1));
    }
  }
}

}  // namespace

void extract_from_script(std::string_view host, std::size_t begin, std::size_t end, HostKind kind,
                         const HostLines& lines, Extraction& out) {
  std::unique_ptr<TSParser, ParserDeleter> parser(ts_parser_new());
  const TSLanguage* language = kind == HostKind::TypeScript ? tree_sitter_typescript()
                               : kind == HostKind::Tsx      ? tree_sitter_tsx()
                                                            : tree_sitter_javascript();
  if (!ts_parser_set_language(parser.get(), language)) {
    out.problems.push_back({lines.at(begin), "the script grammar does not load"});
    return;
  }
  // tree-sitter's error recovery can take minutes on a small hostile input (a kilobyte of
  // unbalanced quotes and template literals); ordinary code parses at megabytes a second, so a
  // budget of a second and a second more per MiB of script stops only the former.
  const std::size_t bytes = end - begin;
  const std::uint64_t budget_us =
      1'000'000 + static_cast<std::uint64_t>(bytes) * 1'000'000 / (1 << 20);
  ts_parser_set_timeout_micros(parser.get(), budget_us);
  std::unique_ptr<TSTree, TreeDeleter> tree(ts_parser_parse_string(
      parser.get(), nullptr, host.data() + begin, static_cast<std::uint32_t>(bytes)));
  if (!tree) {
    out.problems.push_back(
        {lines.at(begin),
         fmt::format("the script parser gave up after {:.1f} s without a syntax tree (its limit "
                     "for {} bytes of script), so no shader was taken from it",
                     static_cast<double>(budget_us) / 1e6, bytes),
         true});
    return;
  }
  Script script(host, begin, lines, out);
  script.visit(ts_tree_root_node(tree.get()));
}

}  // namespace shadecheck::sources
