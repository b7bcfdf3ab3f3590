#include "fuzz/glsl_mutator.h"

#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "validator/tokens.h"

namespace shadecheck::fuzz {
namespace {

using validator::Token;

constexpr std::array<std::string_view, 18> kTypes = {
    "float", "vec2",  "vec3",  "vec4", "int",  "ivec2", "ivec3",     "ivec4",       "bool",
    "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4",  "sampler2D", "samplerCube", "void"};
constexpr std::array<std::string_view, 3> kPrecisions = {"lowp", "mediump", "highp"};
constexpr std::array<std::string_view, 8> kQualifiers = {
    "attribute", "uniform", "varying", "const", "in", "out", "inout", "invariant"};
constexpr std::array<std::string_view, 13> kBinary = {
    "+", "-", "*", "/", "<", ">", "<=", ">=", "==", "!=", "&&", "||", "^^"};
constexpr std::array<std::string_view, 5> kAssign = {"=", "+=", "-=", "*=", "/="};
// Values at the edges of what the precisions hold: fp16's largest, float's largest and smallest,
// the integer limits, signed zero.
constexpr std::array<std::string_view, 20> kNumbers = {
    "0",          "1",     "-1",      "0.0",     "1.0",    "0.5",      "2.0",
    "1e38",       "1e-38", "65504.0", "65520.0", "3.4e38", "1e-45",    "2147483647",
    "0x7fffffff", "255",   "8",       "-0.0",    "1e5",    "0.0000001"};
constexpr std::array<std::string_view, 32> kBuiltins = {
    "normalize", "dot",         "max",         "min",     "clamp", "mix",      "length",
    "pow",       "sqrt",        "inversesqrt", "abs",     "sign",  "floor",    "fract",
    "mod",       "step",        "smoothstep",  "reflect", "cross", "distance", "exp",
    "log",       "exp2",        "log2",        "sin",     "cos",   "tan",      "atan",
    "texture2D", "textureCube", "dFdx",        "fwidth"};
constexpr std::array<std::string_view, 8> kBuiltinVariables = {
    "gl_FragColor",   "gl_Position",    "gl_FragCoord",  "gl_PointSize",
    "gl_FrontFacing", "gl_FragData[0]", "gl_PointCoord", "gl_MaxVertexAttribs"};
// Names the WebGL and GLSL ES rules refuse: reserved prefixes, a double underscore, and one past
// WebGL 1's 256-character limit.
constexpr std::array<std::string_view, 5> kReservedNames = {
    "webgl_a", "_webgl_b", "gl_c", "d__e",
    "n2345678901234567890123456789012345678901234567890123456789012345678901234567890123456789"
    "0123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890"
    "12345678901234567890123456789012345678901234567890123456789012345678901234567890"};
constexpr std::array<std::string_view, 11> kSwizzles = {"x",   "xy", "xyz", "xyzw", "rgb", "a",
                                                        "zyx", "s",  "stp", "xx",   "wwww"};
constexpr std::array<std::string_view, 13> kDirectives = {
    "#define N 4",
    "#define F(x) (x)",
    "#extension GL_OES_standard_derivatives : enable",
    "#extension GL_EXT_frag_depth : require",
    "#extension all : warn",
    "#pragma optimize(off)",
    "#line 100",
    "#undef N",
    "#version 100",
    "#ifdef GL_ES\nprecision mediump float;\n#endif",
    "#if 0\n#endif",
    "precision highp float;",
    "precision lowp int;"};

bool is_one_of(std::string_view text, auto const& words) {
  return std::find(words.begin(), words.end(), text) != words.end();
}

// A statement of a function body: its tokens end in ';' at the body's level of parentheses.
struct Span {
  std::size_t begin = 0;  // byte offsets into the source
  std::size_t end = 0;
};

class Mutation {
 public:
  Mutation(std::string_view source, std::uint32_t seed)
      : source_(source), tokens_(validator::tokenize(source)), rng_(seed) {
    find_structure();
  }

  std::string apply() {
    // Each kind is tried in a random order until one applies to this source.
    std::array<int, 13> kinds{};
    for (int i = 0; i < static_cast<int>(kinds.size()); ++i) kinds[static_cast<std::size_t>(i)] = i;
    std::shuffle(kinds.begin(), kinds.end(), rng_);
    for (const int kind : kinds) {
      std::string out;
      if (try_kind(kind, out)) return out;
    }
    return std::string(source_);
  }

 private:
  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  template <typename Words>
  std::string_view pick_word(const Words& words) {
    return words[pick(words.size())];
  }
  bool chance(int percent) { return static_cast<int>(pick(100)) < percent; }

  std::string replaced(std::size_t begin, std::size_t end, std::string_view with) const {
    std::string out(source_.substr(0, begin));
    out += with;
    out += source_.substr(end);
    return out;
  }
  std::string replaced(const Token& t, std::string_view with) const {
    return replaced(t.offset, t.offset + t.text.size(), with);
  }
  std::string inserted(std::size_t at, std::string_view text) const {
    return replaced(at, at, text);
  }

  // Records the identifiers, the statements of function bodies and the places a statement or a
  // top-level declaration can go.
  void find_structure() {
    int braces = 0;
    int parens = 0;
    std::size_t statement_start = 0;
    bool statement_open = false;
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      const Token& t = tokens_[i];
      if (t.kind == Token::Kind::Comment || t.in_directive) continue;
      if (t.kind == Token::Kind::Identifier && !is_one_of(t.text, kTypes) &&
          !is_one_of(t.text, kPrecisions) && !is_one_of(t.text, kQualifiers))
        identifiers_.push_back(std::string(t.text));
      const std::size_t after = t.offset + t.text.size();
      if (t.text == "(") ++parens;
      if (t.text == ")") parens = std::max(0, parens - 1);
      if (t.text == "{" || t.text == "}" || (t.text == ";" && parens == 0)) {
        if (t.text == "{") ++braces;
        if (t.text == "}") braces = std::max(0, braces - 1);
        if (t.text == ";" && statement_open && braces > 0)
          statements_.push_back({statement_start, after});
        if (braces > 0) body_places_.push_back(after);
        if (braces == 0) top_places_.push_back(after);
        statement_open = false;
        continue;
      }
      if (!statement_open) {
        statement_start = t.offset;
        statement_open = true;
      }
    }
    std::sort(identifiers_.begin(), identifiers_.end());
    identifiers_.erase(std::unique(identifiers_.begin(), identifiers_.end()), identifiers_.end());
  }

  std::string_view some_name() {
    if (!identifiers_.empty() && chance(70)) return identifiers_[pick(identifiers_.size())];
    return chance(80) ? pick_word(kBuiltinVariables) : pick_word(kReservedNames);
  }
  std::string new_name(char prefix) {
    if (chance(10)) return std::string(pick_word(kReservedNames));
    return prefix + std::to_string(pick(8));
  }

  std::string expression(int depth) {
    const std::size_t kind = depth <= 0 ? pick(2) : pick(9);
    switch (kind) {
      case 0:
        return std::string(some_name());
      case 1:
        return std::string(pick_word(kNumbers));
      case 2:
        return (chance(50) ? "-" : "!") + expression(depth - 1);
      case 3:
        return "(" + expression(depth - 1) + " " + std::string(pick_word(kBinary)) + " " +
               expression(depth - 1) + ")";
      case 4: {
        std::string call = std::string(pick_word(kBuiltins)) + "(" + expression(depth - 1);
        for (std::size_t n = pick(3); n > 0; --n) call += ", " + expression(depth - 1);
        return call + ")";
      }
      case 5: {
        std::string made = std::string(pick_word(kTypes)) + "(" + expression(depth - 1);
        for (std::size_t n = pick(4); n > 0; --n) made += ", " + expression(depth - 1);
        return made + ")";
      }
      case 6:
        return expression(depth - 1) + "." + std::string(pick_word(kSwizzles));
      case 7:
        return std::string(some_name()) + "[" + expression(depth - 1) + "]";
      default:
        return "(" + expression(depth - 1) + " ? " + expression(depth - 1) + " : " +
               expression(depth - 1) + ")";
    }
  }

  std::string statement(int depth) {
    switch (depth <= 0 ? pick(4) : pick(10)) {
      case 0:
        return std::string(pick_word(kTypes)) + " " + new_name('v') + " = " + expression(2) + ";";
      case 1:
        return std::string(some_name()) + " = " + expression(2) + ";";
      case 2:
        return std::string(some_name()) + " " + std::string(pick_word(kAssign)) + " " +
               expression(2) + ";";
      case 3:
        return "gl_FragColor = vec4(" + expression(2) + ");";
      case 4:
        return "if (" + expression(2) + ") { " + statement(depth - 1) + " }";
      case 5:
        return "if (" + expression(1) + ") " + statement(depth - 1) + " else " +
               statement(depth - 1);
      case 6:
        return "for (int i = 0; i < " + std::string(pick_word(kNumbers)) + "; i++) { " +
               statement(depth - 1) + " }";
      case 7:
        return "while (" + expression(1) + ") { " + statement(depth - 1) + " }";
      case 8:
        return std::string(chance(50) ? "discard;" : (chance(50) ? "return;" : "break;"));
      default:
        return "{ " + statement(depth - 1) + " " + statement(depth - 1) + " }";
    }
  }

  std::string top_level() {
    const std::string type(pick_word(kTypes));
    switch (pick(5)) {
      case 0:
        return "uniform " + type + " " + new_name('u') + ";";
      case 1:
        return std::string(chance(50) ? "varying " : "attribute ") +
               std::string(pick_word(kPrecisions)) + " " + type + " " + new_name('a') + ";";
      case 2:
        return type + " f" + std::to_string(pick(4)) + "(" + type + " a) { return " +
               expression(2) + "; }";
      case 3:
        return "struct S" + std::to_string(pick(4)) + " { " + type + " a; " +
               std::string(pick_word(kTypes)) + " b[2]; };";
      default:
        return "const " + type + " " + new_name('c') + " = " + expression(2) + ";";
    }
  }

  const Token* token_where(auto const& accept) {
    std::vector<const Token*> found;
    for (const Token& t : tokens_)
      if (t.kind != Token::Kind::Comment && accept(t)) found.push_back(&t);
    return found.empty() ? nullptr : found[pick(found.size())];
  }

  bool try_kind(int kind, std::string& out) {
    switch (kind) {
      case 0: {  // an identifier for another
        const Token* t = token_where([](const Token& x) {
          return x.kind == Token::Kind::Identifier && !is_one_of(x.text, kTypes);
        });
        if (t == nullptr) return false;
        out = replaced(*t, some_name());
        return true;
      }
      case 1: {  // a type for another
        const Token* t = token_where([](const Token& x) { return is_one_of(x.text, kTypes); });
        if (t == nullptr) return false;
        out = replaced(*t, pick_word(kTypes));
        return true;
      }
      case 2: {  // a number at an edge
        const Token* t = token_where([](const Token& x) { return x.kind == Token::Kind::Number; });
        if (t == nullptr) return false;
        out = replaced(*t, pick_word(kNumbers));
        return true;
      }
      case 3: {  // an operator of the same kind
        const Token* t = token_where([](const Token& x) {
          return is_one_of(x.text, kBinary) || is_one_of(x.text, kAssign);
        });
        if (t == nullptr) return false;
        out = replaced(*t, is_one_of(t->text, kBinary) ? pick_word(kBinary) : pick_word(kAssign));
        return true;
      }
      case 4: {  // a precision or a storage qualifier changed, or dropped
        const Token* t = token_where([](const Token& x) {
          return is_one_of(x.text, kPrecisions) || is_one_of(x.text, kQualifiers);
        });
        if (t == nullptr) return false;
        const bool precision = is_one_of(t->text, kPrecisions);
        out = replaced(*t, chance(20)
                               ? std::string_view{}
                               : (precision ? pick_word(kPrecisions) : pick_word(kQualifiers)));
        return true;
      }
      case 5: {  // a statement removed
        if (statements_.empty()) return false;
        const Span s = statements_[pick(statements_.size())];
        out = replaced(s.begin, s.end, "");
        return true;
      }
      case 6: {  // a statement copied to another place in a body
        if (statements_.empty() || body_places_.empty()) return false;
        const Span s = statements_[pick(statements_.size())];
        out = inserted(body_places_[pick(body_places_.size())],
                       " " + std::string(source_.substr(s.begin, s.end - s.begin)));
        return true;
      }
      case 7: {  // two statements swapped
        if (statements_.size() < 2) return false;
        Span a = statements_[pick(statements_.size())];
        Span b = statements_[pick(statements_.size())];
        if (a.begin == b.begin) return false;
        if (b.begin < a.begin) std::swap(a, b);
        if (a.end > b.begin) return false;
        out = std::string(source_.substr(0, a.begin));
        out += source_.substr(b.begin, b.end - b.begin);
        out += source_.substr(a.end, b.begin - a.end);
        out += source_.substr(a.begin, a.end - a.begin);
        out += source_.substr(b.end);
        return true;
      }
      case 8: {  // a statement made from the grammar
        if (body_places_.empty()) return false;
        out = inserted(body_places_[pick(body_places_.size())], " " + statement(2));
        return true;
      }
      case 9: {  // a declaration or a function at the top level
        const std::size_t at = top_places_.empty() ? 0 : top_places_[pick(top_places_.size())];
        out = inserted(at, "\n" + top_level() + "\n");
        return true;
      }
      case 10: {  // a preprocessor line, at the start of a line
        std::vector<std::size_t> line_starts{0};
        for (std::size_t i = 0; i < source_.size(); ++i)
          if (source_[i] == '\n') line_starts.push_back(i + 1);
        out = inserted(line_starts[pick(line_starts.size())],
                       std::string(pick_word(kDirectives)) + "\n");
        return true;
      }
      case 11: {  // an identifier passed through a built-in
        const Token* t = token_where([](const Token& x) {
          return x.kind == Token::Kind::Identifier && !x.in_directive && !is_one_of(x.text, kTypes);
        });
        if (t == nullptr) return false;
        out = replaced(*t, std::string(pick_word(kBuiltins)) + "(" + std::string(t->text) + ")");
        return true;
      }
      default: {  // a swizzle after an identifier
        const Token* t = token_where([](const Token& x) {
          return x.kind == Token::Kind::Identifier && !x.in_directive && !is_one_of(x.text, kTypes);
        });
        if (t == nullptr) return false;
        out = inserted(t->offset + t->text.size(), "." + std::string(pick_word(kSwizzles)));
        return true;
      }
    }
  }

  std::string_view source_;
  std::vector<Token> tokens_;
  std::mt19937 rng_;
  std::vector<std::string> identifiers_;
  std::vector<Span> statements_;
  std::vector<std::size_t> body_places_;
  std::vector<std::size_t> top_places_;
};

}  // namespace

std::string mutate_glsl(std::string_view source, std::uint32_t seed, std::size_t max_size) {
  // A mutation that would not fit is tried again with the next seed, a few times; then the
  // source itself, cut to the size, is what fits.
  for (std::uint32_t attempt = 0; attempt < 4; ++attempt) {
    std::string out = Mutation(source, seed + attempt).apply();
    if (out.size() <= max_size) return out;
  }
  return std::string(source.substr(0, max_size));
}

}  // namespace shadecheck::fuzz
