// lightmapper.h's gazebo (../shared/assets/gazebo: one glTF mesh on one node) placed on an
// N × N grid in memory: the scene of bench_scale and of the tests whose instances light each
// other (a corner instance fed by the ones further in).
#pragma once

#include <algorithm>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "cooker/import/scene.h"

namespace glim::test {

// Replaces the scene's one instance by N² copies, `pitch` metres apart (0 = 1.5 × the model's
// footprint in the ground plane, so that none overlaps). Returns the pitch used, or 0 when the
// scene does not hold exactly one instance.
inline float gridTheGazebo(cook::Scene& scene, int n, float pitch = 0.0f) {
  if (scene.instances.size() != 1) return 0.0f;
  cook::Bounds b;
  const cook::Instance model = scene.instances.front();
  for (const cook::Primitive& p : scene.meshes[size_t(model.mesh)].primitives)
    for (const glm::vec3& v : p.positions) b.extend(glm::vec3(model.transform * glm::vec4(v, 1.0f)));
  const float footprint = std::max(b.max.x - b.min.x, b.max.z - b.min.z);
  if (!(pitch > 0.0f)) pitch = 1.5f * footprint;
  scene.instances.clear();
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      cook::Instance inst = model;
      inst.name = model.name + "_" + std::to_string(x) + "_" + std::to_string(z);
      const glm::vec3 offset(float(x) * pitch - 0.5f * float(n - 1) * pitch, 0.0f,
                             float(z) * pitch - 0.5f * float(n - 1) * pitch);
      inst.transform = glm::translate(glm::mat4(1.0f), offset) * model.transform;
      scene.instances.push_back(inst);
    }
  return pitch;
}

}  // namespace glim::test
