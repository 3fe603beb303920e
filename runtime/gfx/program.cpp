#include "runtime/gfx/program.h"

#include <vector>

namespace glim::gfx {
namespace {

bool isSamplerType(GLenum type) {
  switch (type) {
    case GL_SAMPLER_2D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_2D_ARRAY:
      return true;
    default:
      return false;
  }
}

Result<ShaderName> compile(GLenum type, std::string_view name, const std::string& source) {
  ShaderName shader(glCreateShader(type));
  const char* text = source.c_str();
  glShaderSource(shader.get(), 1, &text, nullptr);
  glCompileShader(shader.get());
  GLint ok = 0;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(size_t(len > 1 ? len : 1), '\0');
    glGetShaderInfoLog(shader.get(), GLsizei(log.size()), nullptr, log.data());
    return makeError(std::string(name) + ": compile failed: " + log.data());
  }
  return shader;
}

// True when the text declares a sampler outside comments (the assembled text has no comments
// stripped, so look for the keyword as a token at the start of a declaration).
bool declaresSampler(const std::string& text) {
  size_t pos = 0;
  while ((pos = text.find("sampler", pos)) != std::string::npos) {
    size_t lineStart = text.rfind('\n', pos);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    std::string_view before(text.data() + lineStart, pos - lineStart);
    if (before.find("//") == std::string_view::npos) return true;
    pos += 7;
  }
  return false;
}

}  // namespace

void resolveLocations(Program& p) {
  UniformLocations& u = p.locations_;
  auto at = [&](const char* name) { return p.uniform(name); };
  u.viewProj = at("u_viewProj");
  u.model = at("u_model");
  u.normalMatrix = at("u_normalMatrix");
  u.posOrigin = at("u_posOrigin");
  u.posExtent = at("u_posExtent");
  u.uv0Xform = at("u_uv0Xform");
  u.uv1Xform = at("u_uv1Xform");
  u.cameraPos = at("u_cameraPos");
  u.exposure = at("u_exposure");
  u.baseColor = at("u_baseColor");
  u.alphaCutoff = at("u_alphaCutoff");
  u.emissive = at("u_emissive");
  u.metalRough = at("u_metalRough");
  u.normalScale = at("u_normalScale");
  u.occlusionStrength = at("u_occlusionStrength");
  const char* xforms[5] = {"u_txBase", "u_txMetalRough", "u_txNormal", "u_txOcclusion", "u_txEmissive"};
  const char* slots[5] = {"u_baseColorTex", "u_metalRoughTex", "u_normalTex", "u_occlusionTex", "u_emissiveTex"};
  for (int i = 0; i < 5; ++i) {
    u.slotXform[i] = at(xforms[i]);
    p.units_.slot[i] = p.samplerUnit(slots[i]);
  }
  u.lumaMax = at("u_lumaMax");
  u.probeSh[0] = at("u_probeShR");
  u.probeSh[1] = at("u_probeShG");
  u.probeSh[2] = at("u_probeShB");
  u.probeShadow = at("u_probeShadow");
  u.sunDir = at("u_sunDir");
  u.sunRadiance = at("u_sunRadiance");
  u.dfSoftness = at("u_dfSoftness");
  u.shadowMatrix = at("u_shadowMatrix");
  u.shadowNormalOffset = at("u_shadowNormalOffset");
  u.shadowParams = at("u_shadowParams");
  u.shadowTexel = at("u_shadowTexel");
  u.envInfo = at("u_envInfo");
  u.envRoughness = at("u_envRoughness");
  u.skyForward = at("u_skyForward");
  u.skyRight = at("u_skyRight");
  u.skyUp = at("u_skyUp");
  u.step = at("u_step");
  u.exponent = at("u_exponent");
  SamplerUnits& t = p.units_;
  t.lightmap0 = p.samplerUnit("u_lightmap0");
  t.lightmap1 = p.samplerUnit("u_lightmap1");
  t.environment = p.samplerUnit("u_environment");
  t.shadowMap = p.samplerUnit("u_shadowMap");
  t.skinLut = p.samplerUnit("u_skinLut");
  t.source = p.samplerUnit("u_source");
}

GLint Program::uniform(const char* name) const {
  auto it = uniforms_.find(name);
  return it == uniforms_.end() ? -1 : it->second;
}

int Program::samplerUnit(const char* name) const {
  auto it = samplers_.find(name);
  return it == samplers_.end() ? -1 : it->second;
}

Result<std::unique_ptr<Program>> linkProgram(FeatureLevel level, ShaderKey key, std::string_view vsName,
                                             std::string_view fsName, const std::string& vertexSource,
                                             const std::string& fragmentSource) {
  const std::string what = std::string(vsName) + "+" + std::string(fsName) + " [" + describeKey(key) + "]";
  if (declaresSampler(vertexSource))
    return makeError(what + ": the vertex stage declares a sampler (no vertex textures in glim)");
  auto vs = compile(GL_VERTEX_SHADER, vsName, vertexSource);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, fsName, fragmentSource);
  if (!fs) return fs.error();

  auto program = std::make_unique<Program>();
  program->program_ = ProgramName(glCreateProgram());
  program->key_ = key;
  program->entries_ = std::string(vsName) + "|" + std::string(fsName);
  GLuint p = program->program_.get();
  glAttachShader(p, vs->get());
  glAttachShader(p, fs->get());
  const char* attributes[kAttrCount] = {"a_position", "a_normal", "a_tangent", "a_uv0", "a_uv1", "a_curvature"};
  for (GLuint i = 0; i < kAttrCount; ++i) glBindAttribLocation(p, i, attributes[i]);
  if (level == FeatureLevel::Gl3) glBindFragDataLocation(p, 0, "fragColor");
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(size_t(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(p, GLsizei(log.size()), nullptr, log.data());
    return makeError(what + ": link failed: " + log.data());
  }
  glDetachShader(p, vs->get());
  glDetachShader(p, fs->get());

  GLint count = 0;
  glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
  int units = 0;
  // Sampler units are set with the program current, and no program is left current
  // (restoring the previous one would be wrong where the caller deleted it). A
  // gfx::StateCache user binds the program it got right after getting it, so the
  // cache's idea of the current program is stale only between the two calls.
  glUseProgram(p);
  for (GLint i = 0; i < count; ++i) {
    char name[128] = {};
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(p, GLuint(i), sizeof name, nullptr, &size, &type, name);
    std::string n(name);
    if (n.size() > 3 && n.ends_with("[0]")) n.resize(n.size() - 3);
    GLint location = glGetUniformLocation(p, name);
    program->uniforms_[n] = location;
    if (isSamplerType(type)) {
      for (GLint k = 0; k < size; ++k) glUniform1i(location + k, units + k);
      program->samplers_[n] = units;
      units += size;
    }
  }
  glUseProgram(0);
  resolveLocations(*program);
  const int budget = fragmentSamplerBudget(level);
  if (units > budget)
    return makeError(what + ": " + std::to_string(units) + " active samplers, over the " + featureLevelName(level) +
                     " budget of " + std::to_string(budget));
  return program;
}

ProgramCache::ProgramCache(FeatureLevel level, ShaderOptions options) : level_(level), options_(options) {
  // In ProgramKind's order.
  entries_ = {{"mesh.vert", "mesh.frag"}, {"fullscreen.vert", "sky.frag"}, {"fullscreen.vert", "esm_blur.frag"}};
}

Result<Program*> ProgramCache::get(ProgramKind kind, ShaderKey key) { return get(uint32_t(kind), key); }

Result<Program*> ProgramCache::get(std::string_view vertexEntry, std::string_view fragmentEntry, ShaderKey key) {
  uint32_t id = 0;
  while (id < entries_.size() && (entries_[id].first != vertexEntry || entries_[id].second != fragmentEntry)) ++id;
  if (id == entries_.size()) entries_.emplace_back(std::string(vertexEntry), std::string(fragmentEntry));
  return get(id, key);
}

Result<Program*> ProgramCache::get(uint32_t entryId, ShaderKey key) {
  const uint64_t id = (uint64_t(entryId) << 32) | key.bits;
  auto it = programs_.find(id);
  if (it != programs_.end()) return it->second.get();
  if (std::string problem = keyProblem(key, level_); !problem.empty())
    return makeError("shader permutation [" + describeKey(key) + "]: " + problem);
  const auto& [vertexEntry, fragmentEntry] = entries_[entryId];
  auto vs = assembleShader(level_, ShaderStage::Vertex, vertexEntry, key, options_);
  if (!vs) return vs.error();
  auto fs = assembleShader(level_, ShaderStage::Fragment, fragmentEntry, key, options_);
  if (!fs) return fs.error();
  auto program = linkProgram(level_, key, vertexEntry, fragmentEntry, *vs, *fs);
  if (!program) return program.error();
  Program* raw = program->get();
  programs_.emplace(id, std::move(*program));
  return raw;
}

}  // namespace glim::gfx
