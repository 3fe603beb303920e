// What each cook target gets: the table of docs/targets.md in code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "runtime/format/level.h"

namespace glim::pack {

enum ShaderDialect : uint32_t {
  kDialectEssl100 = 1u << 0,  // GLES2 feature level, GLSL ES 1.00, <= 8 fragment samplers
  kDialectGlsl330 = 1u << 1,  // GL3 feature level, GLSL 330 core
};

struct TargetProfile {
  format::Target target;
  const char* name;
  uint32_t shaderDialects;     // ShaderDialect bits the runtime may pick from
  uint32_t maxTextureSize;     // material textures are downsampled (top mips dropped) to fit
  uint32_t maxLightmapPage;    // lightmap atlas page size limit
  // The default lightmap budget (docs/bake.md "Density and probes"): the valid texels of
  // lightmapBudgetPages pages of lightmapBudgetPage² — what a bake without a density or a
  // --lightmap-budget aims for.
  uint32_t lightmapBudgetPage;
  uint32_t lightmapBudgetPages;
  bool indices32;              // 32-bit indices usable (OES_element_index_uint guaranteed / GL3)
  uint32_t environmentSize;    // texels per side of each prefiltered sky level (ENVM)
};

const TargetProfile& targetProfile(format::Target target);
// lightmapBudgetPages × lightmapBudgetPage²: the target's default lightmap budget in texels.
double defaultLightmapBudget(format::Target target);
std::optional<format::Target> parseTarget(const std::string& name);  // "ios" | "mac" | "pc"
std::string dialectNames(uint32_t dialects);                          // "essl100+glsl330"

// Largest vertex count of a primitive with 16-bit indices: 0..65534, so the
// index 0xFFFF (primitive restart on ES 3) never appears.
constexpr uint32_t kMaxVertices16 = 65535;

}  // namespace glim::pack
