// What every static surface and the sky send towards a capture point in one radiosity pass, as data
// (docs/bake.md "GL raster capture"). A backend that renders the scene instead of tracing rays
// (gl_capture.h) cannot call a RadianceFn from its shaders; the radiosity hands it this instead,
// before each pass's captures (RadianceCapture::setSurfaceRadiance). It holds what the pass's
// RadianceFn computes at a hit: the previous pass's outgoing radiance read from the lightmap
// pages or interpolated between a vertex-lit mesh's vertices, the shape lights' and the sky's
// radiance where the pass sees emitters.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook {

// Outgoing radiance of one lightmap page: linear RGB, row-major, width×height, row 0 at v = 0.
struct SurfaceRadiancePage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

struct SurfaceRadiance {
  // Sky on a miss: uniform `sky`, or where skyWidth > 0 an equirectangular image in the
  // convention of cooker/radiosity/sky.h (u = 0.5 + atan2(d.x, −d.z)/2π, v = acos(d.y)/π,
  // nearest texel, row 0 at the zenith) times skyScale.
  glm::vec3 sky{0.0f};
  int skyWidth = 0, skyHeight = 0;
  std::vector<float> skyRgb;
  float skyScale = 1.0f;
  // The previous pass's outgoing radiance per lightmap texel. Pages are stacked into one
  // texture on upload. `bilinear`: read between texel centres as the radiosity's CPU shader
  // does (its pages are dilated past the charts' edges); off: the nearest texel.
  std::vector<SurfaceRadiancePage> pages;
  bool bilinear = false;
  // Per Scene::instances index (missing entries: no page, radiance 0): which page the
  // instance's TEXCOORD_1 addresses, its atlas rectangle (page uv = uv1 · scale + offset), and a
  // uniform radiance added to everything it sends (probe-lit instances: their constant
  // outgoing radiance).
  struct Instance {
    int page = -1;
    glm::vec2 uvScale{1.0f}, uvOffset{0.0f};
    glm::vec3 radiance{0.0f};
    // Per-vertex outgoing radiance, [primitive][vertex] of the instance's mesh (the radiosity's
    // vertex-lit meshes, cooker/radiosity/radiosity.cpp HitShader::fieldAt): interpolated across
    // each triangle with the hit's barycentrics (perspective-correct, so the same world-space
    // weights as a ray's hit) and added to what the instance sends. Empty, or a primitive
    // whose list is shorter than its vertices: none (0) for that primitive.
    std::vector<std::vector<glm::vec3>> vertexRadiance{};  // {}: aggregate initialisers of the first four stay complete
  };
  std::vector<Instance> instances;
  // Emitted radiance per Scene::materials index (missing: 0), added to the page's value.
  std::vector<glm::vec3> materialEmissive;
  // Radiance per Scene::shapeLights index (missing: 0). Shape lights are drawn (tessellated
  // spheres, boxes) in every capture but an occlusionOnly one (the Embree occlusion rays ignore
  // them too): a black one still blocks, as in the Embree capture, where the radiosity's
  // shader returns their radiance only in the pass that sees the emitters. They send it from both
  // sides (that shader ignores the side), and a ray that meets one from inside counts as a back face.
  std::vector<glm::vec3> shapeLightRadiance;

  // shapeLightRadiance from the scene's shape lights (ShapeLight::radiance).
  void shapeLightsFromScene(const Scene& scene) {
    shapeLightRadiance.clear();
    for (const ShapeLight& l : scene.shapeLights) shapeLightRadiance.push_back(l.radiance);
  }

  // materialEmissive from the scene's materials (Material::emissive).
  void emissiveFromScene(const Scene& scene) {
    materialEmissive.clear();
    for (const Material& m : scene.materials) materialEmissive.push_back(m.emissive);
  }
};

}  // namespace glim::cook
