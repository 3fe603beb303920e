// Small scenes built in code for the tests and benchmarks: boxes made of lightmapped faces, ground
// quads, occluders.
#pragma once

#include <array>
#include <utility>

#include "cooker/import/scene.h"

namespace glim::test {

// Adds an axis-aligned box [lo, hi] whose six faces face inward (a room) or outward
// (a solid), one lightmap chart per face in a 3×2 grid of the UV square.
inline void addBox(cook::Scene& s, glm::vec3 lo, glm::vec3 hi, bool inward, int material) {
  cook::Primitive p;
  const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}};
  // Outward counter-clockwise quads (corner indices x + 2y + 4z).
  const std::array<std::array<int, 4>, 6> faces = {{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (int f = 0; f < 6; ++f) {
    glm::vec3 q[4];
    for (int k = 0; k < 4; ++k) q[k] = c[faces[size_t(f)][size_t(k)]];
    if (inward) std::swap(q[1], q[3]);
    glm::vec3 n = glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));
    glm::vec2 cell(float(f % 3) / 3.0f, float(f / 3) / 2.0f);
    const glm::vec2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    uint32_t base = uint32_t(p.positions.size());
    for (int k = 0; k < 4; ++k) {
      p.positions.push_back(q[k]);
      p.normals.push_back(n);
      // 10 % gutter inside each cell.
      p.uv1.push_back(cell + (glm::vec2(0.05f) + corner[k] * 0.9f) * glm::vec2(1.0f / 3.0f, 0.5f));
      p.uv0.push_back(corner[k]);
    }
    for (uint32_t t : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + t);
  }
  p.material = material;
  cook::Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  cook::Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = true;
  s.instances.push_back(inst);
}

// Moves the mesh of the last instance into the one before it as a second primitive and drops
// the instance: one instance made of two parts. Their lightmap UVs are squeezed into the left
// and the right 40 % of the UV square, a fifth of it apart, so that no lookup of one part
// reads the other's texels.
inline void mergeLastTwoInstances(cook::Scene& s) {
  cook::Primitive moved = s.meshes[size_t(s.instances.back().mesh)].primitives.front();
  s.instances.pop_back();
  cook::Mesh& kept = s.meshes[size_t(s.instances.back().mesh)];
  for (glm::vec2& uv : kept.primitives.front().uv1) uv.x *= 0.4f;
  for (glm::vec2& uv : moved.uv1) uv.x = 0.6f + 0.4f * uv.x;
  kept.primitives.push_back(moved);
}

inline int addMaterial(cook::Scene& s, glm::vec3 albedo, glm::vec3 emissive = glm::vec3(0.0f)) {
  cook::Material m;
  m.baseColorFactor = glm::vec4(albedo, 1.0f);
  m.metallicFactor = 0.0f;
  m.emissive = emissive;
  s.materials.push_back(m);
  return int(s.materials.size() - 1);
}

// A lightmapped ground quad of half-size h at y = 0 facing up.
inline void addGround(cook::Scene& s, float h, int material) {
  cook::Primitive p;
  p.positions = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
  p.normals.assign(4, {0, 1, 0});
  p.uv1 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = material;
  cook::Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  cook::Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = true;
  s.instances.push_back(inst);
}

// A closed box [lo, hi] with no normals and no lightmap UVs, not lightmapped: faces outward (a solid
// occluder) or inward (inside = front).
inline void addClosedBox(cook::Scene& s, glm::vec3 lo, glm::vec3 hi, bool inward) {
  cook::Primitive p;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) p.positions.push_back({x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z});
  p.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  if (inward)
    for (size_t t = 0; t < p.indices.size(); t += 3) std::swap(p.indices[t + 1], p.indices[t + 2]);
  cook::Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  cook::Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  s.instances.push_back(inst);
}

// The occluder form: outward faces.
inline void addSolidBox(cook::Scene& s, glm::vec3 lo, glm::vec3 hi) { addClosedBox(s, lo, hi, /*inward=*/false); }

}  // namespace glim::test
