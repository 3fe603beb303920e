// What the renderer keeps of a level after upload: GPU geometry and textures,
// and of the level's records only what drawing reads (materials, instances'
// placement and lighting, probe volumes, the environment's parameters, the sun).
// Stream bytes, texel data and lightmap images stay with the caller's Level.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "platform/result.h"
#include "runtime/format/level.h"
#include "runtime/gfx/geometry.h"
#include "runtime/gfx/gl_objects.h"
#include "runtime/math/probe_sampling.h"
#include "runtime/render/renderer.h"

namespace glim::render {

struct GpuPrimitive {
  gfx::Geometry geometry;
  glm::vec3 posOrigin{0.0f}, posExtent{1.0f};
  glm::vec4 uv0Xform{1.0f, 1.0f, 0.0f, 0.0f};
  glm::vec2 uv1Origin{0.0f}, uv1Extent{1.0f};
  uint32_t material = format::kNone;
  uint32_t flags = 0;
};

struct GpuMesh {
  std::vector<GpuPrimitive> primitives;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

struct SceneInstance {
  uint32_t mesh = 0;
  format::InstanceLighting lighting = format::InstanceLighting::Dynamic;
  uint32_t lightmapPage = format::kNone;
  glm::vec4 lightmapScaleOffset{1.0f, 1.0f, 0.0f, 0.0f};
  std::vector<uint32_t> materials;  // per primitive, kNone = the primitive's own
  // Moved by setInstanceTransform:
  glm::mat4 transform{1.0f};
  glm::mat3 normalMatrix{1.0f};
  glm::vec3 worldMin{0.0f}, worldMax{0.0f};
  bool probeCached = false;
  math::ProbeSample probe;
};

struct EnvironmentInfo {
  float size = 0.0f, levelCount = 0.0f, rgbmRange = 1.0f;
  float roughness[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  float skyIrradianceLuma = 0.0f;  // exposure.h skyIrradianceLuma; 0 without an environment
};

struct Scene {
  std::vector<GpuMesh> meshes;
  std::vector<format::Material> materials;
  std::vector<gfx::Texture> textures;
  std::vector<gfx::Texture> lightmap0, lightmap1;
  gfx::Texture environment;
  gfx::Texture skinLut;
  gfx::Geometry fullscreen;  // one triangle covering the viewport
  std::vector<SceneInstance> instances;
  std::vector<format::ProbeGrid> probeGrids;
  EnvironmentInfo env;
  float lumaMax = 1.0f;
  bool dfShadow = false;  // the lightmaps hold the DF static shadow
  bool sun = false;
  glm::vec3 sunToLight{0.0f, 1.0f, 0.0f};
  glm::vec3 sunRadiance{0.0f};
  float dynamicShadowDistance = 40.0f;  // the level's
  glm::vec3 levelMin{0.0f}, levelMax{0.0f};

  const format::Material* materialOf(const SceneInstance& inst, size_t primIndex) const;
};

// Uploads geometry and textures; GL errors raised on the way are returned.
Result<Scene> uploadScene(const format::Level& level, const RenderSettings& settings);

// The world-space box of a local box under m.
void worldBounds(const glm::mat4& m, const glm::vec3& lo, const glm::vec3& hi, glm::vec3& outLo, glm::vec3& outHi);

}  // namespace glim::render
