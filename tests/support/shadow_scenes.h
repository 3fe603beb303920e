// Scenes with analytic shadows for the static-shadow tests and benchmark: a lightmapped
// ground at y = 0 under a large horizontal plate (not lightmapped) whose straight edge
// x = plateEdge casts a straight shadow edge; helpers that bake the DF and find the
// reconstructed edge along lightmap rows.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/shadow/distance_field.h"
#include "cooker/shadow/shadow_map.h"
#include "cooker/texels/texels.h"
#include "runtime/math/static_shadow.h"

namespace glim::test {

inline void addQuadMesh(cook::Scene& s, std::vector<glm::vec3> corners, bool lightmapped) {
  cook::Primitive p;
  p.positions = std::move(corners);
  const glm::vec3 n = glm::normalize(glm::cross(p.positions[2] - p.positions[0], p.positions[1] - p.positions[0]));
  p.normals.assign(4, n);
  p.uv1 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.indices = {0, 2, 1, 0, 3, 2};
  cook::Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  cook::Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = lightmapped;
  s.instances.push_back(inst);
}

// Ground [-h, h]² at y = 0, normal +y, u along +x (instance 0).
inline void addShadowGround(cook::Scene& s, float h) {
  addQuadMesh(s, {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}}, true);
}

// Plate at height y over x ∈ [x0, edge], z ∈ [-zh, zh], not lightmapped.
inline void addPlate(cook::Scene& s, float x0, float edge, float y, float zh) {
  addQuadMesh(s, {{x0, y, -zh}, {edge, y, -zh}, {edge, y, zh}, {x0, y, zh}}, false);
}

inline void addSun(cook::Scene& s, glm::vec3 direction) {
  cook::PunctualLight sun;
  sun.type = cook::PunctualType::Directional;
  sun.direction = glm::normalize(direction);
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
}

// Where the plate's edge x = edge at height y shadows the ground (shadow for x below it).
inline float analyticEdgeX(float edge, float y, glm::vec3 sunDirection) {
  glm::vec3 d = glm::normalize(sunDirection);
  return edge - y * d.x / d.y;
}

struct ShadowBake {
  cook::AtlasLayout atlas;
  cook::TexelSet texels;
  std::unique_ptr<cook::RadianceCapture> capture;
  std::optional<cook::ShadowMap> map;
};

inline ShadowBake prepareShadowBake(const cook::Scene& s, float texelsPerMeter = 4.0f) {
  ShadowBake b;
  cook::AtlasOptions ao;
  ao.texelsPerMeter = texelsPerMeter;
  auto atlas = cook::packAtlas(s, ao);
  if (!atlas) return b;
  b.atlas = *atlas;
  b.texels = cook::rasterizeTexels(s, b.atlas);
  auto capture = cook::makeEmbreeCapture(s);
  if (capture) b.capture = std::move(*capture);
  return b;
}

struct EdgeCrossing {
  float x = 0.0f;          // world x of the reconstructed edge
  float texelPitch = 0.0f; // world metres between the two texel centres it lies between
};

// Along page row `row` of atlas entry `entry`: where the bilinearly filtered DF (sampled
// through the runtime's filter) crosses 0.5, between texel centres, mapped to world x by the
// texels' own positions. Empty if the row has no single crossing.
inline std::optional<EdgeCrossing> findEdgeOnRow(const cook::TexelSet& texels, const cook::AtlasEntry& entry,
                                                 const std::vector<uint8_t>& df, int row) {
  const cook::TexelPage& page = texels.pages[size_t(entry.page)];
  std::optional<EdgeCrossing> found;
  for (int x = entry.x; x + 1 < entry.x + entry.width; ++x) {
    const size_t i0 = size_t(row) * size_t(page.size) + size_t(x), i1 = i0 + 1;
    if (!page.texels[i0].valid() || !page.texels[i1].valid()) continue;
    auto sample = [&](float t) {
      return math::sampleShadowDfBilinear(df.data(), page.size, 1, 0, (float(x) + 0.5f + t) / float(page.size),
                                          (float(row) + 0.5f) / float(page.size));
    };
    const float a = sample(0.0f) - 0.5f, b = sample(1.0f) - 0.5f;
    if ((a < 0.0f) == (b < 0.0f)) continue;
    if (found) return std::nullopt;  // more than one crossing: not a single straight edge
    // The filter is linear between the two centres along a row: solve, then check through the filter.
    const float t = a / (a - b);
    EdgeCrossing c;
    c.x = page.texels[i0].position.x + t * (page.texels[i1].position.x - page.texels[i0].position.x);
    c.texelPitch = std::fabs(page.texels[i1].position.x - page.texels[i0].position.x);
    if (std::fabs(sample(t) - 0.5f) > 1e-4f) return std::nullopt;
    found = c;
  }
  return found;
}

struct EdgeError {
  float maxTexels = 0.0f;   // worst |reconstructed − analytic| over the rows, in lightmap texels
  float meanTexels = 0.0f;
  int rows = 0;             // rows with a crossing
  int rowsWithout = 0;      // rows where the crossing was missing or not single
};

// Edge error over the entry's rows at least `marginTexels` from its border.
inline EdgeError measureEdge(const cook::TexelSet& texels, const cook::AtlasEntry& entry,
                             const std::vector<uint8_t>& df, float analyticX, int marginTexels = 2) {
  EdgeError e;
  double sum = 0.0;
  for (int row = entry.y + marginTexels; row < entry.y + entry.height - marginTexels; ++row) {
    auto c = findEdgeOnRow(texels, entry, df, row);
    if (!c) {
      ++e.rowsWithout;
      continue;
    }
    const float err = std::fabs(c->x - analyticX) / c->texelPitch;
    e.maxTexels = std::max(e.maxTexels, err);
    sum += err;
    ++e.rows;
  }
  e.meanTexels = e.rows ? float(sum / e.rows) : 0.0f;
  return e;
}

}  // namespace glim::test
