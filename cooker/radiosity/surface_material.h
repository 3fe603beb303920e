// What a bake point's surface reflects and emits: linear albedo (base colour
// factor × texture, sampled at the point's UV0) and emitted radiance
// (emissive factor × strength × emissive texture). Metals: see docs/bake.md —
// for now they reflect diffusely with their base colour as albedo.
#pragma once

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook {

struct SurfaceMaterial {
  glm::vec3 albedo{0.8f};
  glm::vec3 emission{0.0f};
  bool doubleSided = false;
};

// Material of primitive `primitive` of mesh `mesh` at barycentric point `bary` of triangle `triangle`.
SurfaceMaterial surfaceMaterialAt(const Scene& scene, int mesh, int primitive, uint32_t triangle,
                                  const glm::vec3& bary);

// At vertex `vertex` of a primitive.
SurfaceMaterial surfaceMaterialAtVertex(const Scene& scene, int mesh, int primitive, uint32_t vertex);

}  // namespace glim::cook
