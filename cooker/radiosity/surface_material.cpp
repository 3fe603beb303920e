#include "cooker/radiosity/surface_material.h"

#include <algorithm>
#include <cmath>

namespace glim::cook {

namespace {

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

glm::vec2 applyTransform(const TextureRef& ref, glm::vec2 uv) {
  if (!ref.transform) return uv;
  const TextureTransform& t = *ref.transform;
  float c = std::cos(t.rotation), s = std::sin(t.rotation);
  glm::vec2 scaled = uv * t.scale;
  return glm::vec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y) + t.offset;
}

// Bilinear, repeat-wrapped sample (RGB) of an RGBA8 image, sRGB-decoded or linear.
glm::vec3 sampleRgb(const Image& img, glm::vec2 uv, bool srgb) {
  float fx = uv.x * float(img.width) - 0.5f, fy = uv.y * float(img.height) - 0.5f;
  float x0f = std::floor(fx), y0f = std::floor(fy);
  float tx = fx - x0f, ty = fy - y0f;
  auto wrap = [](long v, int n) { long m = v % n; return int(m < 0 ? m + n : m); };
  auto texel = [&](long x, long y) {
    const uint8_t* p = &img.rgba[(size_t(wrap(y, img.height)) * size_t(img.width) + size_t(wrap(x, img.width))) * 4];
    if (!srgb) return glm::vec3(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
    return glm::vec3(srgbToLinear(p[0] / 255.0f), srgbToLinear(p[1] / 255.0f), srgbToLinear(p[2] / 255.0f));
  };
  long x0 = long(x0f), y0 = long(y0f);
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx), ty);
}

glm::vec3 textureFactor(const Scene& scene, const TextureRef& ref, const Primitive& prim, const uint32_t* idx,
                        const float* w, int count, bool srgb = true) {
  if (!ref.valid() || size_t(ref.image) >= scene.images.size()) return glm::vec3(1.0f);
  const Image& img = scene.images[size_t(ref.image)];
  if (!img.loaded()) return glm::vec3(1.0f);
  int set = ref.transform && ref.transform->texCoord >= 0 ? ref.transform->texCoord : ref.texCoord;
  const std::vector<glm::vec2>& uvs = set == 1 ? prim.uv1 : prim.uv0;
  if (uvs.size() != prim.positions.size()) return glm::vec3(1.0f);
  glm::vec2 uv(0.0f);
  for (int k = 0; k < count; ++k) uv += w[k] * uvs[idx[k]];
  return sampleRgb(img, applyTransform(ref, uv), srgb);
}

SurfaceMaterial evaluate(const Scene& scene, const Primitive& prim, const uint32_t* idx, const float* w, int count) {
  SurfaceMaterial m;
  if (prim.material < 0 || size_t(prim.material) >= scene.materials.size()) return m;  // glTF default material
  const Material& mat = scene.materials[size_t(prim.material)];
  m.albedo = glm::clamp(glm::vec3(mat.baseColorFactor) * textureFactor(scene, mat.baseColorTexture, prim, idx, w, count),
                        glm::vec3(0.0f), glm::vec3(1.0f));
  m.emission = mat.emissive;
  if (mat.emissive != glm::vec3(0.0f)) m.emission *= textureFactor(scene, mat.emissiveTexture, prim, idx, w, count);
  m.doubleSided = mat.doubleSided;
  if (mat.metallicFactor > 0.5f) {
    const glm::vec3 mr = textureFactor(scene, mat.metallicRoughnessTexture, prim, idx, w, count, /*srgb=*/false);
    m.metallic = std::clamp(mat.metallicFactor * mr.b, 0.0f, 1.0f);
    m.roughness = std::clamp(mat.roughnessFactor * mr.g, 0.0f, 1.0f);
  }
  return m;
}

}  // namespace

SurfaceMaterial surfaceMaterialAt(const Scene& scene, int mesh, int primitive, uint32_t triangle, const glm::vec3& bary) {
  const Primitive& prim = scene.meshes[size_t(mesh)].primitives[size_t(primitive)];
  const uint32_t* idx = &prim.indices[size_t(triangle) * 3];
  const float w[3] = {bary.x, bary.y, bary.z};
  return evaluate(scene, prim, idx, w, 3);
}

SurfaceMaterial surfaceMaterialAtVertex(const Scene& scene, int mesh, int primitive, uint32_t vertex) {
  const Primitive& prim = scene.meshes[size_t(mesh)].primitives[size_t(primitive)];
  const float w[1] = {1.0f};
  return evaluate(scene, prim, &vertex, w, 1);
}

}  // namespace glim::cook
