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
  // instance's TEXCOORD_1 addresses, its atlas rectangle (page uv = uv1 · scale + offset), a
  // uniform radiance added to everything it sends (probe-lit instances: their constant
  // outgoing radiance), and per primitive and vertex of its mesh a radiance interpolated
  // across each triangle (vertex-lit meshes; empty: none).
  struct Instance {
    int page = -1;
    glm::vec2 uvScale{1.0f}, uvOffset{0.0f};
    glm::vec3 radiance{0.0f};
    std::vector<std::vector<glm::vec3>> vertexRadiance;  // [primitive][vertex]
  };
  std::vector<Instance> instances;
  // Emitted radiance per Scene::materials index (missing: 0), added to the page's value.
  std::vector<glm::vec3> materialEmissive;
  // Radiance of each Scene::shapeLights entry (missing: 0). A shape light blocks whatever its
  // radiance, as it does for the Embree capture's rays.
  std::vector<glm::vec3> shapeLightRadiance;

  // materialEmissive from the scene's materials (Material::emissive).
  void emissiveFromScene(const Scene& scene) {
    materialEmissive.clear();
    for (const Material& m : scene.materials) materialEmissive.push_back(m.emissive);
  }
};

}  // namespace glim::cook
