#include "cooker/shadow/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cooker/parallel/parallel_for.h"
#include "cooker/report/image_file.h"

namespace glim::cook {
namespace {

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? std::string("scene") : std::filesystem::path(scene.sourcePath).filename().string();
}

struct LightTriangle {
  glm::vec3 p[3];  // (u, v) in texels, z = depth in metres from depthOrigin
};

// Rasterises one triangle into rows [rowBegin, rowEnd): texel centres inside (edges
// inclusive, either winding) keep the smaller biased depth.
void rasterise(const LightTriangle& t, int size, int rowBegin, int rowEnd, float constantBias, float slopeBias,
               float maxSlopeBias, std::vector<float>& depth) {
  const glm::vec3 &a = t.p[0], &b = t.p[1], &c = t.p[2];
  const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (std::fabs(area) < 1e-12f) return;  // edge-on to the light: casts nothing
  // Depth plane z = a.z + gx·(x − a.x) + gy·(y − a.y).
  const float gx = ((b.z - a.z) * (c.y - a.y) - (c.z - a.z) * (b.y - a.y)) / area;
  const float gy = ((c.z - a.z) * (b.x - a.x) - (b.z - a.z) * (c.x - a.x)) / area;
  const float bias = constantBias + std::min(slopeBias * (std::fabs(gx) + std::fabs(gy)), maxSlopeBias);
  const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) - 0.5f)));
  const int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}) - 0.5f)));
  const int y0 = std::max(rowBegin, int(std::floor(std::min({a.y, b.y, c.y}) - 0.5f)));
  const int y1 = std::min(rowEnd - 1, int(std::ceil(std::max({a.y, b.y, c.y}) - 0.5f)));
  const float sign = area > 0.0f ? 1.0f : -1.0f;
  auto edge = [sign](const glm::vec3& p, const glm::vec3& q, float x, float y) {
    return sign * ((q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x));
  };
  auto inside = [&](float cx, float cy) {
    return edge(a, b, cx, cy) >= 0.0f && edge(b, c, cx, cy) >= 0.0f && edge(c, a, cx, cy) >= 0.0f;
  };
  for (int y = y0; y <= y1; ++y) {
    const float cy = float(y) + 0.5f;
    // The covered span of a convex triangle on this row: solve each edge for x, then settle
    // the two ends with the exact test so the span is exactly the inside texels.
    float lo = float(x0), hi = float(x1);
    const glm::vec3* v[4] = {&a, &b, &c, &a};
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 &p = *v[k], &q = *v[k + 1];
      const float slope = -sign * (q.y - p.y);  // d edge / dx
      const float at0 = edge(p, q, 0.5f, cy);   // edge at the centre of column 0
      if (slope > 0.0f) lo = std::max(lo, std::floor(-at0 / slope) - 1.0f);
      else if (slope < 0.0f) hi = std::min(hi, std::ceil(-at0 / slope) + 1.0f);
      else if (at0 < 0.0f) hi = lo - 1.0f;
    }
    int xs = std::max(x0, int(lo)), xe = std::min(x1, int(hi));
    while (xs <= xe && !inside(float(xs) + 0.5f, cy)) ++xs;
    while (xe >= xs && !inside(float(xe) + 0.5f, cy)) --xe;
    float* row = depth.data() + size_t(y) * size_t(size);
    const float rowDepth = a.z + gy * (cy - a.y) + bias;
    for (int x = xs; x <= xe; ++x) row[x] = std::min(row[x], rowDepth + gx * (float(x) + 0.5f - a.x));
  }
}

}  // namespace

glm::vec3 ShadowMap::project(const glm::vec3& world) const {
  return {(glm::dot(world, right) - origin.x) / texelSize, (glm::dot(world, up) - origin.y) / texelSize,
          glm::dot(world, direction) - depthOrigin};
}

float ShadowMap::lit(const glm::vec3& world) const {
  const glm::vec3 p = project(world);
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  if (!(fx >= 0.0f && fy >= 0.0f && fx < float(size) && fy < float(size))) return 1.0f;  // outside every caster
  return p.z <= depth[size_t(fy) * size_t(size) + size_t(fx)] ? 1.0f : 0.0f;
}

Result<ShadowMap> renderShadowMap(const Scene& scene, const glm::vec3& direction, const ShadowMapOptions& options) {
  const std::string name = sceneName(scene);
  if (options.resolution < 16 || options.resolution > 32768)
    return makeError(name + ": shadow map: resolution " + std::to_string(options.resolution) +
                     " outside 16..32768");
  if (!(glm::length(direction) > 1e-6f) || !std::isfinite(glm::length(direction)))
    return makeError(name + ": shadow map: light direction is zero or not finite");

  ShadowMap map;
  map.size = options.resolution;
  map.direction = glm::normalize(direction);
  const glm::vec3 helper = std::fabs(map.direction.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  map.right = glm::normalize(glm::cross(helper, map.direction));
  map.up = glm::cross(map.direction, map.right);

  // Static triangles in light space (metres), and their bounds.
  std::vector<LightTriangle> triangles;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Instance& inst : scene.instances) {
    if (inst.dynamic || inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    for (const Primitive& prim : scene.meshes[size_t(inst.mesh)].primitives) {
      for (size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
        LightTriangle t;
        for (int k = 0; k < 3; ++k) {
          const uint32_t index = prim.indices[i + size_t(k)];
          if (index >= prim.positions.size()) return makeError(name + ": shadow map: index out of range");
          const glm::vec3 w = glm::vec3(inst.transform * glm::vec4(prim.positions[index], 1.0f));
          t.p[k] = {glm::dot(w, map.right), glm::dot(w, map.up), glm::dot(w, map.direction)};
          lo = glm::min(lo, t.p[k]);
          hi = glm::max(hi, t.p[k]);
        }
        triangles.push_back(t);
      }
    }
  }
  if (triangles.empty()) return makeError(name + ": shadow map: no static geometry casts a shadow");

  // Square map over the larger extent, one empty texel of margin each side.
  const float side = std::max({hi.x - lo.x, hi.y - lo.y, 1e-3f});
  map.texelSize = side / float(map.size - 2);
  const glm::vec2 centre = 0.5f * (glm::vec2(lo) + glm::vec2(hi));
  map.origin = centre - glm::vec2(0.5f * map.texelSize * float(map.size));
  map.depthOrigin = lo.z;
  for (LightTriangle& t : triangles)
    for (glm::vec3& p : t.p)
      p = {(p.x - map.origin.x) / map.texelSize, (p.y - map.origin.y) / map.texelSize, p.z - map.depthOrigin};
  map.rasterisedTriangles = triangles.size();

  map.depth.assign(size_t(map.size) * size_t(map.size), ShadowMap::kNothing);
  const float constantBias = options.constantBias * map.texelSize;
  const float maxSlopeBias = options.maxSlopeBias * map.texelSize;
  // Bands of rows; every band scans all triangles (cheap next to the fill) and writes only its rows.
  constexpr size_t kBandRows = 32;
  parallelFor(size_t(map.size), kBandRows, options.threads, [&](size_t begin, size_t end) {
    for (const LightTriangle& t : triangles) {
      const float ty0 = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), ty1 = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
      if (ty1 < float(begin) || ty0 > float(end)) continue;
      rasterise(t, map.size, int(begin), int(end), constantBias, options.slopeBias, maxSlopeBias, map.depth);
    }
  });
  return map;
}

Result<ShadowMap> renderSunShadowMap(const Scene& scene, const ShadowMapOptions& options) {
  const PunctualLight* sun = scene.sun();
  if (!sun) return makeError(sceneName(scene) + ": shadow map: the scene has no directional light");
  return renderShadowMap(scene, sun->direction, options);
}

Status writeShadowMapPng(const std::string& path, const ShadowMap& map, int maxSize) {
  if (map.size <= 0 || map.depth.size() != size_t(map.size) * size_t(map.size))
    return makeError(path + ": shadow map is empty");
  const int factor = std::max(1, (map.size + std::max(1, maxSize) - 1) / std::max(1, maxSize));
  const int out = (map.size + factor - 1) / factor;
  float far = 0.0f;
  for (float d : map.depth)
    if (d != ShadowMap::kNothing) far = std::max(far, d);
  std::vector<uint8_t> grey(size_t(out) * size_t(out), 0);
  for (int y = 0; y < out; ++y) {
    for (int x = 0; x < out; ++x) {
      float nearest = ShadowMap::kNothing;
      for (int sy = y * factor; sy < std::min(map.size, (y + 1) * factor); ++sy)
        for (int sx = x * factor; sx < std::min(map.size, (x + 1) * factor); ++sx)
          nearest = std::min(nearest, map.depth[size_t(sy) * size_t(map.size) + size_t(sx)]);
      if (nearest == ShadowMap::kNothing) continue;
      const float t = far > 0.0f ? std::clamp(nearest / far, 0.0f, 1.0f) : 0.0f;
      grey[size_t(y) * size_t(out) + size_t(x)] = uint8_t(std::lround(255.0f - 223.0f * t));  // nearest = 255
    }
  }
  return writePng(path, out, out, 1, grey);
}

}  // namespace glim::cook
