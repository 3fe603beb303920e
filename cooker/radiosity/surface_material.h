// What a bake point's surface reflects and emits: linear albedo (base colour
// factor × texture, sampled at the point's UV0) and emitted radiance
// (emissive factor × strength × emissive texture), and the metallic workflow's inputs.
// Metals (docs/bake.md "Metals"): with the plan's Effect::Metals the radiosity reflects
// metallic points specularly (metal_environment.h) and takes their albedo as the diffuse
// part, base × (1 − metallic); without it (the interim) they reflect diffusely with their
// base colour as albedo, which is what `albedo` holds here.
#pragma once

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook {

struct SurfaceMaterial {
  glm::vec3 albedo{0.8f};
  glm::vec3 emission{0.0f};
  bool doubleSided = false;
  // metallicFactor × metallicRoughness texture (B), roughnessFactor × (G): read only where the
  // material is metallic (metallicFactor > 0.5, the plan's rule); 0 and 1 elsewhere, and for
  // the glTF default material (which the plan does not count as a metal either).
  float metallic = 0.0f;
  float roughness = 1.0f;
};

// Material of primitive `primitive` of mesh `mesh` at barycentric point `bary` of triangle `triangle`.
SurfaceMaterial surfaceMaterialAt(const Scene& scene, int mesh, int primitive, uint32_t triangle,
                                  const glm::vec3& bary);

// At vertex `vertex` of a primitive.
SurfaceMaterial surfaceMaterialAtVertex(const Scene& scene, int mesh, int primitive, uint32_t vertex);

}  // namespace glim::cook
