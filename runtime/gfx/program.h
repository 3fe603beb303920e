// Linked programs and the lazy per-key cache. At link time every program is
// checked against the feature level's budgets: its active fragment samplers
// (from glGetActiveUniform) must fit the sampler budget, and the vertex stage
// declares no sampler at all (no vertex textures, which ES 2.0 devices may not
// have: GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS may be 0). Each active sampler gets
// its own texture unit, in declaration order, fixed at link time.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "platform/gl.h"
#include "platform/result.h"
#include "runtime/gfx/geometry.h"
#include "runtime/gfx/gl_objects.h"
#include "runtime/gfx/shader_library.h"

namespace glim::gfx {

// The uniforms the renderer sets, resolved once at link time (-1 where the
// permutation does not use one; GL ignores a set of -1).
struct UniformLocations {
  GLint viewProj = -1, model = -1, normalMatrix = -1, posOrigin = -1, posExtent = -1, uv0Xform = -1, uv1Xform = -1;
  GLint cameraPos = -1, exposure = -1;
  GLint baseColor = -1, alphaCutoff = -1, emissive = -1, metalRough = -1, normalScale = -1, occlusionStrength = -1;
  GLint slotXform[5] = {-1, -1, -1, -1, -1};  // u_txBase, u_txMetalRough, u_txNormal, u_txOcclusion, u_txEmissive
  GLint lumaMax = -1;
  GLint probeSh[3] = {-1, -1, -1}, probeShadow = -1;
  GLint sunDir = -1, sunRadiance = -1, dfSoftness = -1;
  GLint shadowMatrix = -1, shadowNormalOffset = -1, shadowParams = -1, shadowTexel = -1;
  GLint envInfo = -1, envRoughness = -1;
  GLint skyForward = -1, skyRight = -1, skyUp = -1;
  GLint step = -1, exponent = -1;  // the ESM blur
};

// Texture units of the renderer's samplers, resolved at link time (-1: unused).
struct SamplerUnits {
  int slot[5] = {-1, -1, -1, -1, -1};  // u_baseColorTex, u_metalRoughTex, u_normalTex, u_occlusionTex, u_emissiveTex
  int lightmap0 = -1, lightmap1 = -1, environment = -1, shadowMap = -1, skinLut = -1, source = -1;
};

class Program;
void resolveLocations(Program& program);  // fills locations() and units(); linkProgram calls it

class Program {
 public:
  GLuint name() const { return program_.get(); }
  // The renderer's uniforms and samplers, resolved at link time.
  const UniformLocations& locations() const { return locations_; }
  const SamplerUnits& units() const { return units_; }
  // By name, for test rigs with their own uniforms: -1 when the uniform is not
  // active in this permutation (setting it is then a no-op).
  GLint uniform(const char* name) const;
  // Texture unit of an active sampler uniform, -1 when the permutation does not use it.
  int samplerUnit(const char* name) const;
  int samplerCount() const { return static_cast<int>(samplers_.size()); }
  const std::map<std::string, int>& samplers() const { return samplers_; }
  ShaderKey key() const { return key_; }
  // "mesh.vert|mesh.frag": the entry files it was made from.
  const std::string& entries() const { return entries_; }

 private:
  friend void resolveLocations(Program&);
  friend Result<std::unique_ptr<Program>> linkProgram(FeatureLevel, ShaderKey, std::string_view, std::string_view,
                                                      const std::string&, const std::string&);
  ProgramName program_;
  ShaderKey key_;
  std::string entries_;
  UniformLocations locations_;
  SamplerUnits units_;
  std::unordered_map<std::string, GLint> uniforms_;
  std::map<std::string, int> samplers_;
};

// Compiles and links already assembled sources; `vsName`/`fsName` name them in
// errors. Checks the budgets above.
Result<std::unique_ptr<Program>> linkProgram(FeatureLevel level, ShaderKey key, std::string_view vsName,
                                             std::string_view fsName, const std::string& vertexSource,
                                             const std::string& fragmentSource);

// The renderer's programs: a pair of entry files each.
enum class ProgramKind : uint32_t { Mesh, Sky, EsmBlur };

class ProgramCache {
 public:
  ProgramCache(FeatureLevel level, ShaderOptions options);
  // The program of (kind, key), compiled on first use; looked up by an integer.
  Result<Program*> get(ProgramKind kind, ShaderKey key);
  // The same for any pair of entry files (test rigs); the pair is given an id once.
  Result<Program*> get(std::string_view vertexEntry, std::string_view fragmentEntry, ShaderKey key);
  size_t size() const { return programs_.size(); }
  FeatureLevel level() const { return level_; }
  const ShaderOptions& options() const { return options_; }
  // Every program compiled so far, ordered by (entry pair id, key bits); for
  // reports: Program::entries(), key() and samplerCount().
  const std::map<uint64_t, std::unique_ptr<Program>>& programs() const { return programs_; }

 private:
  Result<Program*> get(uint32_t entryId, ShaderKey key);
  FeatureLevel level_;
  ShaderOptions options_;
  std::vector<std::pair<std::string, std::string>> entries_;  // index = id; ProgramKind's first
  std::map<uint64_t, std::unique_ptr<Program>> programs_;
};

}  // namespace glim::gfx
