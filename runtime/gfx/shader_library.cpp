#include "runtime/gfx/shader_library.h"

#include <set>

namespace glim::gfx {
namespace embedded {
extern const EmbeddedShaderFile k_gles2[];
extern const std::size_t k_gles2_count;
extern const EmbeddedShaderFile k_gl3[];
extern const std::size_t k_gl3_count;
}  // namespace embedded

namespace {

std::optional<std::string_view> findIn(const EmbeddedShaderFile* files, size_t count, std::string_view name) {
  for (size_t i = 0; i < count; ++i)
    if (name == files[i].name) return std::string_view(files[i].text);
  return std::nullopt;
}

// Expands `#include "name"` lines (each file once, like an include guard).
Status expand(FeatureLevel level, std::string_view fileName, std::string_view text, std::set<std::string>& seen,
              std::string& out) {
  size_t pos = 0;
  int line = 1;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    size_t first = l.find_first_not_of(" \t");
    if (first != std::string_view::npos && l.substr(first).starts_with("#include")) {
      size_t q0 = l.find('"'), q1 = q0 == std::string_view::npos ? q0 : l.find('"', q0 + 1);
      if (q1 == std::string_view::npos)
        return makeError(std::string(fileName) + ":" + std::to_string(line) + ": malformed #include");
      std::string name(l.substr(q0 + 1, q1 - q0 - 1));
      auto inc = shaderFile(level, name);
      if (!inc)
        return makeError(std::string(fileName) + ":" + std::to_string(line) + ": #include \"" + name +
                         "\": no such shader file");
      if (seen.insert(name).second) {
        if (Status s = expand(level, name, *inc, seen, out); !s) return s;
      }
    } else {
      out.append(l);
      out += '\n';
    }
    pos = end + 1;
    ++line;
  }
  return {};
}

}  // namespace

std::optional<std::string_view> shaderFile(FeatureLevel level, std::string_view name) {
  if (level == FeatureLevel::Gl3)
    if (auto f = findIn(embedded::k_gl3, embedded::k_gl3_count, name)) return f;
  return findIn(embedded::k_gles2, embedded::k_gles2_count, name);
}

Result<std::string> assembleShader(FeatureLevel level, ShaderStage stage, std::string_view entry, ShaderKey key,
                                   const ShaderOptions& options) {
  auto text = shaderFile(level, entry);
  if (!text) return makeError("shader " + std::string(entry) + ": no such file for " + featureLevelName(level));
  std::string out;
  if (level == FeatureLevel::Gles2) {
    out = "#version 100\n";
    if (stage == ShaderStage::Fragment)
      out += options.fragmentHighp ? "precision highp float;\n" : "precision mediump float;\n";
    else
      out += "precision highp float;\n";
  } else {
    out = "#version 330 core\n";
  }
  out += stage == ShaderStage::Vertex ? "#define GLIM_VERTEX 1\n" : "#define GLIM_FRAGMENT 1\n";
  // GLIM_HIGHP: the stage computes in fp32 (every GL3 stage, ES vertex stages, ES fragment
  // stages on devices with highp).
  if (level == FeatureLevel::Gl3 || stage == ShaderStage::Vertex || options.fragmentHighp)
    out += "#define GLIM_HIGHP 1\n";
  out += keyDefines(key);
  std::set<std::string> seen;
  std::string name = "prelude.glsl";
  auto prelude = shaderFile(level, name);
  if (!prelude) return makeError(std::string("shader prelude.glsl missing for ") + featureLevelName(level));
  seen.insert(name);
  if (Status s = expand(level, name, *prelude, seen, out); !s) return s.error();
  if (Status s = expand(level, entry, *text, seen, out); !s) return s.error();
  return out;
}

}  // namespace glim::gfx
