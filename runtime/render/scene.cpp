#include "runtime/render/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "runtime/gfx/commands.h"
#include "runtime/gfx/texture.h"
#include "runtime/render/exposure.h"

namespace glim::render {
namespace {

bool isPowerOfTwo(uint32_t v) { return v && !(v & (v - 1)); }

gfx::VertexStreamDesc stream(const std::vector<uint8_t>& bytes, int components, gfx::AttribType type, int stride) {
  return {bytes.data(), bytes.size(), components, type, stride};
}

gfx::Texture rgba8(gfx::FeatureLevel level, const std::vector<uint8_t>& rgba, uint32_t w, uint32_t h) {
  gfx::TextureDesc d;
  d.width = int(w);
  d.height = int(h);
  d.data = rgba.data();
  return gfx::createTexture(level, d);
}

}  // namespace

void worldBounds(const glm::mat4& m, const glm::vec3& lo, const glm::vec3& hi, glm::vec3& outLo, glm::vec3& outHi) {
  outLo = glm::vec3(INFINITY);
  outHi = glm::vec3(-INFINITY);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.0f));
    outLo = glm::min(outLo, w);
    outHi = glm::max(outHi, w);
  }
}

const format::Material* Scene::materialOf(const SceneInstance& inst, size_t primIndex) const {
  const GpuPrimitive& p = meshes[inst.mesh].primitives[primIndex];
  uint32_t m = primIndex < inst.materials.size() && inst.materials[primIndex] != format::kNone
                   ? inst.materials[primIndex]
                   : p.material;
  return m < materials.size() ? &materials[m] : nullptr;
}

Result<Scene> uploadScene(const format::Level& L, const RenderSettings& settings) {
  const gfx::FeatureLevel api = settings.level;
  const platform::DeviceCaps& caps = settings.caps;
  Scene s;
  // Meshes.
  s.meshes.resize(L.meshes.size());
  for (size_t mi = 0; mi < L.meshes.size(); ++mi) {
    const format::Mesh& m = L.meshes[mi];
    GpuMesh& g = s.meshes[mi];
    g.boundsMin = glm::make_vec3(m.boundsMin.data());
    g.boundsMax = glm::make_vec3(m.boundsMax.data());
    g.primitives.resize(m.primitives.size());
    for (size_t pi = 0; pi < m.primitives.size(); ++pi) {
      const format::Primitive& p = m.primitives[pi];
      GpuPrimitive& gp = g.primitives[pi];
      gp.material = p.material;
      gp.flags = p.flags;
      const bool indices32 = (p.flags & format::kPrimIndices32) != 0;
      if (indices32 && !caps.ext.OES_element_index_uint)
        return makeError("mesh " + m.name + ": 32-bit indices on a device without OES_element_index_uint "
                         "(cook the level for this target)");
      gfx::GeometryDesc desc;
      if (p.flags & format::kPrimFloatPositions) {
        desc.streams[gfx::kAttrPosition] = stream(p.positions, 3, gfx::AttribType::Float, 12);
      } else {
        desc.streams[gfx::kAttrPosition] = stream(p.positions, 4, gfx::AttribType::Unorm16, 8);
        gp.posOrigin = glm::make_vec3(p.positionOrigin.data());
        gp.posExtent = glm::make_vec3(p.positionExtent.data());
      }
      desc.streams[gfx::kAttrNormal] = stream(p.normals, 2, gfx::AttribType::Snorm16, 4);
      desc.streams[gfx::kAttrTangent] = stream(p.tangents, 4, gfx::AttribType::Snorm16, 8);
      if (p.flags & format::kPrimFloatUv0) {
        desc.streams[gfx::kAttrUv0] = stream(p.uv0, 2, gfx::AttribType::Float, 8);
      } else {
        desc.streams[gfx::kAttrUv0] = stream(p.uv0, 2, gfx::AttribType::Unorm16, 4);
        gp.uv0Xform = glm::vec4(p.uv0Extent[0], p.uv0Extent[1], p.uv0Origin[0], p.uv0Origin[1]);
      }
      if (p.flags & format::kPrimFloatUv1) {
        desc.streams[gfx::kAttrUv1] = stream(p.uv1, 2, gfx::AttribType::Float, 8);
      } else {
        desc.streams[gfx::kAttrUv1] = stream(p.uv1, 2, gfx::AttribType::Unorm16, 4);
        gp.uv1Origin = glm::vec2(p.uv1Origin[0], p.uv1Origin[1]);
        gp.uv1Extent = glm::vec2(p.uv1Extent[0], p.uv1Extent[1]);
      }
      desc.streams[gfx::kAttrCurvature] = stream(p.curvature, 1, gfx::AttribType::Unorm8, 1);
      desc.indices32 = indices32;
      desc.indices = indices32 ? static_cast<const void*>(p.indices32.data()) : p.indices16.data();
      desc.indexCount = p.indexCount();
      gp.geometry = gfx::createGeometry(api, desc);
    }
  }

  // Material textures: RGBA8 with the cooked mip chain. Without full npot support
  // (caps.textureNpot) a texture that is not a power of two has no mips and clamps.
  for (const format::Texture& t : L.textures) {
    const bool fits = caps.textureNpot || (isPowerOfTwo(t.width) && isPowerOfTwo(t.height));
    gfx::TextureDesc d;
    d.width = int(t.width);
    d.height = int(t.height);
    d.mipCount = t.mipCount > 1 && fits ? int(t.mipCount) : 1;
    d.data = t.rgba.data();
    d.repeat = fits;
    s.textures.push_back(gfx::createTexture(api, d));
  }
  // Lightmap pages: bilinear, no mips (the charts' gutters are a few texels).
  for (const format::LightmapPage& page : L.lightmapPages) {
    s.lightmap0.push_back(rgba8(api, page.image0, page.width, page.height));
    s.lightmap1.push_back(rgba8(api, page.image1, page.width, page.height));
  }
  // The skin LUT (a SKIN record's lutTexture, one per level): bilinear and clamped
  // to the edge, unlike the level's repeating copy, for the GLIM_SKIN_LUT permutation.
  for (const format::SkinProfile& sk : L.skins) {
    if (sk.lutTexture >= L.textures.size()) continue;
    const format::Texture& t = L.textures[sk.lutTexture];
    s.skinLut = rgba8(api, t.rgba, t.width, t.height);
    break;
  }
  if (L.hasEnvironment) {
    const format::Environment& e = L.environment;
    if (e.size > 0) s.environment = rgba8(api, e.rgba, e.size, e.size * e.levelCount);
    s.env.size = float(e.size);
    s.env.levelCount = float(e.levelCount);
    s.env.rgbmRange = e.rgbmRange;
    for (size_t k = 0; k < e.roughness.size() && k < 8; ++k) s.env.roughness[k] = e.roughness[k];
    s.env.skyIrradianceLuma = skyIrradianceLuma(e);
  }

  // Full-screen triangle.
  static const float kTriangle[12] = {-1.0f, -1.0f, 0.0f, 1.0f, 3.0f, -1.0f, 0.0f, 1.0f, -1.0f, 3.0f, 0.0f, 1.0f};
  gfx::GeometryDesc tri;
  tri.streams[gfx::kAttrPosition] = {kTriangle, sizeof kTriangle, 4, gfx::AttribType::Float, 16};
  tri.vertexCount = 3;
  s.fullscreen = gfx::createGeometry(api, tri);

  if (std::string errors = gfx::takeGlErrors(); !errors.empty())
    return makeError("uploading the level raised GL error " + errors);

  // What drawing reads of the records.
  s.materials = L.materials;
  s.probeGrids = L.probeGrids;
  s.lumaMax = L.meta.lumaMax;
  s.dfShadow = (L.meta.bakedEffects & format::kBakedStaticShadow) != 0;
  if (L.hasStaticShadow && L.staticShadow.sunIntensity > 0.0f) {
    s.sun = true;
    s.sunToLight = -glm::normalize(glm::make_vec3(L.staticShadow.sunDirection.data()));
    s.sunRadiance = glm::make_vec3(L.staticShadow.sunColor.data()) * L.staticShadow.sunIntensity;
  }
  s.dynamicShadowDistance = L.hasStaticShadow ? L.staticShadow.dynamicShadowDistance : 40.0f;
  s.instances.resize(L.instances.size());
  s.levelMin = glm::vec3(INFINITY);
  s.levelMax = glm::vec3(-INFINITY);
  for (size_t i = 0; i < L.instances.size(); ++i) {
    const format::Instance& inst = L.instances[i];
    SceneInstance& si = s.instances[i];
    si.mesh = inst.mesh;
    si.lighting = inst.lighting;
    si.lightmapPage = inst.lightmapPage;
    si.lightmapScaleOffset = glm::make_vec4(inst.lightmapScaleOffset.data());
    si.materials = inst.materials;
    si.transform = glm::make_mat4(inst.transform.data());
    si.normalMatrix = glm::transpose(glm::inverse(glm::mat3(si.transform)));
    worldBounds(si.transform, s.meshes[inst.mesh].boundsMin, s.meshes[inst.mesh].boundsMax, si.worldMin, si.worldMax);
    s.levelMin = glm::min(s.levelMin, si.worldMin);
    s.levelMax = glm::max(s.levelMax, si.worldMax);
  }
  if (!(s.levelMin.x <= s.levelMax.x)) s.levelMin = glm::vec3(-1.0f), s.levelMax = glm::vec3(1.0f);
  return s;
}

}  // namespace glim::render
