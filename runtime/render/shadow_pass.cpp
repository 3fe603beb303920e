#include "runtime/render/shadow_pass.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/gfx/commands.h"
#include "runtime/gfx/texture.h"
#include "runtime/render/draw_key.h"
#include "runtime/render/material_binding.h"
#include "runtime/render/pass_states.h"

namespace glim::render {

using quality::ShadowStorage;
using quality::ShadowTier;

ShadowProjection computeShadowProjection(const glm::vec3& sunDirection, const glm::vec3& cameraPosition, float radius,
                                         int mapSize, const glm::vec3& levelMin, const glm::vec3& levelMax) {
  ShadowProjection sp;
  glm::vec3 dir = glm::normalize(sunDirection);
  glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  // Light space: origin at the world origin (fixed), looking along the light.
  glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), dir, up);
  // Depth covers the level's bounds (fixed per level, so depth values do not move either).
  float zmin = INFINITY, zmax = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? levelMax.x : levelMin.x, (i & 2) ? levelMax.y : levelMin.y, (i & 4) ? levelMax.z : levelMin.z);
    float z = (lightView * glm::vec4(p, 1.0f)).z;
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  zmin -= 1.0f;
  zmax += 1.0f;
  sp.depthRange = zmax - zmin;
  sp.texelWorld = 2.0f * radius / float(mapSize);
  glm::vec3 c = glm::vec3(lightView * glm::vec4(cameraPosition, 1.0f));
  // Snap the box centre to whole texels: a static edge then lands on the same texels for
  // every camera position, so it does not shimmer while the camera moves.
  c.x = std::round(c.x / sp.texelWorld) * sp.texelWorld;
  c.y = std::round(c.y / sp.texelWorld) * sp.texelWorld;
  glm::mat4 proj = glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, -zmax, -zmin);
  sp.lightViewProj = proj * lightView;
  glm::mat4 bias(0.5f);
  bias[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  sp.shadowMatrix = bias * sp.lightViewProj;
  return sp;
}

Result<ShadowMap> createShadowMap(const quality::TierChoice& tier, bool sun, gfx::FeatureLevel level,
                                  const platform::DeviceCaps& caps) {
  ShadowMap map;
  if (tier.tier == ShadowTier::StaticOnly || !sun) return map;
  map.size = tier.shadowMapSize > 0 ? tier.shadowMapSize : 1024;
  map.esm = tier.tier == ShadowTier::StaticEsm;
  map.packed = tier.storage == ShadowStorage::EsmRgba8 || tier.storage == ShadowStorage::HardRgba8;
  map.esmExponent = tier.esmExponent;
  gfx::TextureDesc desc;
  desc.width = desc.height = map.size;
  desc.filter = gfx::Filter::Nearest;
  switch (tier.storage) {
    case ShadowStorage::EsmFloat32:
      desc.format = gfx::PixelFormat::Float32;
      desc.filter = gfx::Filter::Linear;
      break;
    case ShadowStorage::EsmHalf16:
      desc.format = gfx::PixelFormat::Half16;
      desc.filter = gfx::Filter::Linear;
      break;
    case ShadowStorage::EsmRgba8:
    case ShadowStorage::HardRgba8: desc.format = gfx::PixelFormat::Rgba8; break;
    case ShadowStorage::HardDepthTexture:
      desc.format = gfx::PixelFormat::Depth;
      desc.depthCompare = true;
      break;
    case ShadowStorage::None:
      return makeError("shadow tier " + std::string(quality::tierName(tier.tier)) + " without a storage");
  }
  const std::string what = std::string("dynamic shadow map (") + quality::storageName(tier.storage) + ", " +
                           std::to_string(map.size) + "²)";
  const int targets = map.esm ? 2 : 1;
  for (int i = 0; i < targets; ++i) {
    map.texture[i] = gfx::createTexture(level, desc);
    gfx::FramebufferDesc fb;
    if (desc.format == gfx::PixelFormat::Depth) {
      fb.depthTexture = map.texture[i].get();
    } else {
      fb.color = map.texture[i].get();
      if (i == 0) {
        map.depth = gfx::createDepthRenderbuffer(map.size, map.size, caps.ext.OES_depth24);
        fb.depthBuffer = map.depth.get();
      }
    }
    auto fbo = gfx::createFramebuffer(level, fb, what);
    if (!fbo) return fbo.error();
    map.framebuffer[i] = std::move(*fbo);
  }
  return map;
}

Status renderShadowMap(const ShadowMap& map, const ShadowProjection& shadow, const Scene& scene,
                       gfx::ProgramCache& programs, gfx::StateCache& cache, int& draws,
                       const PassObserver& observer) {
  cache.bindFramebuffer(map.framebuffer[0].get());
  cache.viewport(0, 0, map.size, map.size);
  cache.apply(kShadowCasterState);
  gfx::clearColorDepth(map.packed ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f) : glm::vec4(1.0f));
  // Casters: everything inside the box (static ones too: near the camera the dynamic
  // map is sharper than the DF, and min() with the static value never double-darkens).
  // Both faces are drawn: single-sided casters (a roof quad facing the sun) must cast too;
  // receivers avoid acne by the normal offset and depth bias of the main pass.
  for (const SceneInstance& s : scene.instances) {
    // Light-space rejection: project the instance box and test against the map's square.
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (int c = 0; c < 8; ++c) {
      glm::vec3 p((c & 1) ? s.worldMax.x : s.worldMin.x, (c & 2) ? s.worldMax.y : s.worldMin.y,
                  (c & 4) ? s.worldMax.z : s.worldMin.z);
      glm::vec4 q = shadow.lightViewProj * glm::vec4(p, 1.0f);
      lo = glm::min(lo, glm::vec3(q));
      hi = glm::max(hi, glm::vec3(q));
    }
    if (hi.x < -1.0f || lo.x > 1.0f || hi.y < -1.0f || lo.y > 1.0f) continue;
    const GpuMesh& mesh = scene.meshes[s.mesh];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const GpuPrimitive& gp = mesh.primitives[pi];
      const format::Material* m = scene.materialOf(s, pi);
      if (m && m->alphaMode == format::AlphaMode::Blend) continue;
      const gfx::ShaderKey key = casterKey(m, scene.textures.size(), map.esm, map.packed);
      auto prog = programs.get(gfx::ProgramKind::Mesh, key);
      if (!prog) return prog.error();
      const gfx::Program& p = **prog;
      const gfx::UniformLocations& u = p.locations();
      cache.useProgram(p.name());
      gfx::setUniform(u.viewProj, shadow.lightViewProj);
      gfx::setUniform(u.model, s.transform);
      gfx::setUniform(u.posOrigin, gp.posOrigin);
      gfx::setUniform(u.posExtent, gp.posExtent);
      gfx::setUniform(u.uv0Xform, gp.uv0Xform);
      if (key.has(gfx::kKeyAlphaMask)) bindMaterial(p, m, scene, cache);
      gp.geometry.draw();
      ++draws;
    }
  }
  if (observer) observer("shadow casters", cache);

  if (map.esm) {
    // Separable log-space blur: map 0 -> 1 (horizontal) -> 0 (vertical).
    cache.apply(kFullscreenState);
    const gfx::ShaderKey key{gfx::kKeyShadowEsm | (map.packed ? uint32_t(gfx::kKeyShadowPacked) : 0u) | gfx::kKeySun};
    auto prog = programs.get(gfx::ProgramKind::EsmBlur, key);
    if (!prog) return prog.error();
    const gfx::Program& p = **prog;
    cache.useProgram(p.name());
    gfx::setUniform(p.locations().exponent, map.esmExponent);
    const float texel = 1.0f / float(map.size);
    for (int pass = 0; pass < 2; ++pass) {
      cache.bindFramebuffer(map.framebuffer[1 - pass].get());
      gfx::setUniform(p.locations().step, pass == 0 ? glm::vec2(texel, 0.0f) : glm::vec2(0.0f, texel));
      cache.bindTexture(p.units().source, map.texture[pass].get());
      scene.fullscreen.draw();
    }
    if (observer) observer("esm blur", cache);
  }
  return {};
}

}  // namespace glim::render
