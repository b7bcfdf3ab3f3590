#include "validator/lift.h"

#include <algorithm>
#include <set>
#include <vector>

#include "validator/target.h"
#include "validator/tokens.h"

namespace shadecheck::validator {

namespace {

// Words GLSL ES 3.10 reserves or defines that a GLSL ES 1.00 shader may use as names.
const std::set<std::string_view>& es310_names() {
  static const std::set<std::string_view> names = {"layout",
                                                   "centroid",
                                                   "flat",
                                                   "smooth",
                                                   "uint",
                                                   "uvec2",
                                                   "uvec3",
                                                   "uvec4",
                                                   "switch",
                                                   "case",
                                                   "default",
                                                   "sampler3D",
                                                   "sampler2DShadow",
                                                   "samplerCubeShadow",
                                                   "sampler2DArray",
                                                   "isampler2D",
                                                   "usampler2D",
                                                   "coherent",
                                                   "volatile",
                                                   "restrict",
                                                   "readonly",
                                                   "writeonly",
                                                   "buffer",
                                                   "shared",
                                                   "atomic_uint",
                                                   "image2D",
                                                   "patch",
                                                   "sample",
                                                   "resource",
                                                   "texture",
                                                   "textureLod",
                                                   "textureProj",
                                                   "textureSize",
                                                   "texelFetch",
                                                   "textureGrad",
                                                   "textureOffset",
                                                   "inverse",
                                                   "transpose",
                                                   "determinant",
                                                   "outerProduct",
                                                   "round",
                                                   "roundEven",
                                                   "trunc",
                                                   "modf",
                                                   "isnan",
                                                   "isinf",
                                                   "sinh",
                                                   "cosh",
                                                   "tanh",
                                                   "asinh",
                                                   "acosh",
                                                   "atanh",
                                                   "floatBitsToInt",
                                                   "intBitsToFloat",
                                                   "packHalf2x16",
                                                   "unpackHalf2x16",
                                                   "packSnorm2x16",
                                                   "packUnorm2x16",
                                                   "bitfieldExtract",
                                                   "findLSB",
                                                   "findMSB"};
  return names;
}

// Texture lookups renamed in GLSL ES 3.00.
std::string_view es310_builtin(std::string_view name) {
  if (name == "texture2D" || name == "textureCube") return "texture";
  if (name == "texture2DProj") return "textureProj";
  if (name == "texture2DLod" || name == "textureCubeLod" || name == "texture2DLodEXT" ||
      name == "textureCubeLodEXT")
    return "textureLod";
  if (name == "texture2DProjLod" || name == "texture2DProjLodEXT") return "textureProjLod";
  if (name == "texture2DGradEXT" || name == "textureCubeGradEXT") return "textureGrad";
  if (name == "gl_FragDepthEXT") return "gl_FragDepth";
  return {};
}

// Extensions whose features GLSL ES 3.10 has built in: their #extension lines go.
bool promoted_extension(std::string_view name) {
  return name == "GL_OES_standard_derivatives" || name == "GL_EXT_shader_texture_lod" ||
         name == "GL_EXT_frag_depth" || name == "GL_EXT_draw_buffers";
}

// Built-in functions GLSL ES 3.10 adds to GLSL ES 3.00, which a 3.00 shader may still define
// for itself. The keywords 3.10 adds (buffer, shared, coherent...) are reserved in 3.00 already.
const std::set<std::string_view>& es310_only_builtins() {
  static const std::set<std::string_view> names = {"bitfieldExtract",
                                                   "bitfieldInsert",
                                                   "bitfieldReverse",
                                                   "bitCount",
                                                   "findLSB",
                                                   "findMSB",
                                                   "uaddCarry",
                                                   "usubBorrow",
                                                   "umulExtended",
                                                   "imulExtended",
                                                   "frexp",
                                                   "ldexp",
                                                   "packUnorm4x8",
                                                   "packSnorm4x8",
                                                   "unpackUnorm4x8",
                                                   "unpackSnorm4x8",
                                                   "textureGather",
                                                   "textureGatherOffset",
                                                   "textureGatherOffsets",
                                                   "imageLoad",
                                                   "imageStore",
                                                   "imageSize",
                                                   "memoryBarrier",
                                                   "barrier",
                                                   "groupMemoryBarrier",
                                                   "atomicAdd",
                                                   "atomicMin",
                                                   "atomicMax",
                                                   "atomicAnd",
                                                   "atomicOr",
                                                   "atomicXor",
                                                   "atomicExchange",
                                                   "atomicCompSwap",
                                                   "atomicCounter",
                                                   "atomicCounterIncrement",
                                                   "atomicCounterDecrement"};
  return names;
}

struct Edit {
  std::size_t offset;
  std::size_t length;
  std::string replacement;
};

// GLSL ES 3.00 is 3.10 less some features: the version line changes in place and the names
// 3.10 defines are renamed, so lines, columns (but for those names) and everything else stay.
LiftedSource lift_es300(const SourceFile& source, const std::vector<Token>& tokens) {
  LiftedSource lifted;
  std::vector<Edit> edits;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Hash && i + 2 < tokens.size() && tokens[i + 1].text == "version") {
      edits.push_back({tokens[i + 2].offset, tokens[i + 2].text.size(), "310"});
      continue;
    }
    if (t.kind != Token::Kind::Identifier || !es310_only_builtins().count(t.text)) continue;
    const std::string replacement = std::string(t.text) + "_";
    lifted.renamed[replacement] = std::string(t.text);
    edits.push_back({t.offset, t.text.size(), replacement});
  }
  std::string out;
  std::size_t pos = 0;
  for (const Edit& e : edits) {
    out.append(source.text, pos, e.offset - pos);
    out += e.replacement;
    pos = e.offset + e.length;
  }
  out.append(source.text, pos);
  lifted.text = std::move(out);
  return lifted;
}

}  // namespace

LiftedSource lift_to_es310(const SourceFile& source) {
  LiftedSource lifted;
  const auto tokens = tokenize(source.text);
  if (declared_version(tokens) == 300) return lift_es300(source, tokens);
  const bool fragment = source.stage == Stage::Fragment;
  std::vector<Edit> edits;
  bool has_version = false;
  bool uses_frag_color = false, uses_frag_data = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Hash && i + 1 < tokens.size() && tokens[i + 1].line == t.line) {
      const Token& word = tokens[i + 1];
      std::size_t end = source.text.find('\n', t.offset);
      if (end == std::string::npos) end = source.text.size();
      if (word.text == "version") {
        has_version = true;
        edits.push_back({t.offset, end - t.offset, "#version 310 es"});
      } else if (word.text == "extension" && i + 2 < tokens.size() &&
                 promoted_extension(tokens[i + 2].text)) {
        edits.push_back({t.offset, end - t.offset, ""});
      }
      continue;
    }
    if (t.kind != Token::Kind::Identifier) continue;
    std::string replacement;
    if (t.text == "attribute")
      replacement = "in";
    else if (t.text == "varying")
      replacement = fragment ? "in" : "out";
    else if (t.text == "gl_FragColor") {
      replacement = kLiftedFragColor;
      uses_frag_color = true;
    } else if (t.text == "gl_FragData") {
      replacement = kLiftedFragData;
      uses_frag_data = true;
    } else if (auto b = es310_builtin(t.text); !b.empty())
      replacement = b;
    else if (!t.in_directive && es310_names().count(t.text)) {
      replacement = std::string(t.text) + "_";
      lifted.renamed[replacement] = std::string(t.text);
    }
    if (!replacement.empty()) edits.push_back({t.offset, t.text.size(), replacement});
  }
  std::string declarations;
  if (uses_frag_color)
    declarations +=
        "layout(location = 0) out mediump vec4 " + std::string(kLiftedFragColor) + ";\n";
  if (uses_frag_data)
    declarations +=
        "layout(location = 0) out mediump vec4 " + std::string(kLiftedFragData) + "[1];\n";
  std::string out;
  out.reserve(source.text.size() + 128);
  if (!has_version) out += "#version 310 es\n" + declarations + "#line 1\n";
  std::size_t pos = 0;
  for (const Edit& e : edits) {
    out.append(source.text, pos, e.offset - pos);
    out += e.replacement;
    pos = e.offset + e.length;
    if (has_version && e.replacement == "#version 310 es" && !declarations.empty()) {
      // The version line keeps its number; the declarations sit between it and the next line.
      const auto version_line =
          1 + std::count(source.text.begin(),
                         source.text.begin() + static_cast<std::ptrdiff_t>(pos), '\n');
      out += "\n" + declarations + "#line " + std::to_string(version_line + 1);
    }
  }
  out.append(source.text, pos);
  lifted.text = std::move(out);
  return lifted;
}

}  // namespace shadecheck::validator
