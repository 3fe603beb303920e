#include "cooker/unwrap/mesh_topology.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <tuple>

namespace glim::cook::unwrap {

namespace {

struct PointKey {
  uint32_t x, y, z;
  uint32_t source;  // global vertex index: the tie-break that makes the weld order fixed
};

uint32_t bits(float f) {
  if (f == 0.0f) f = 0.0f;  // -0 and +0 weld
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

}  // namespace

WeldedMesh weldMesh(const Mesh& mesh) {
  WeldedMesh w;
  // Global vertex numbering: the primitives' vertices one after the other.
  std::vector<uint32_t> base(mesh.primitives.size() + 1, 0);
  for (size_t p = 0; p < mesh.primitives.size(); ++p)
    base[p + 1] = base[p] + uint32_t(mesh.primitives[p].positions.size());
  std::vector<PointKey> keys(base.back());
  for (size_t p = 0; p < mesh.primitives.size(); ++p)
    for (size_t v = 0; v < mesh.primitives[p].positions.size(); ++v) {
      const glm::vec3& q = mesh.primitives[p].positions[v];
      keys[base[p] + v] = {bits(q.x), bits(q.y), bits(q.z), uint32_t(base[p] + v)};
    }
  std::sort(keys.begin(), keys.end(), [](const PointKey& a, const PointKey& b) {
    return std::tie(a.x, a.y, a.z, a.source) < std::tie(b.x, b.y, b.z, b.source);
  });
  std::vector<uint32_t> weldOf(keys.size());
  std::vector<glm::dvec3> byKey;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].x != keys[i - 1].x || keys[i].y != keys[i - 1].y || keys[i].z != keys[i - 1].z) {
      float f[3];
      std::memcpy(&f[0], &keys[i].x, 4);
      std::memcpy(&f[1], &keys[i].y, 4);
      std::memcpy(&f[2], &keys[i].z, 4);
      byKey.emplace_back(f[0], f[1], f[2]);
    }
    weldOf[keys[i].source] = uint32_t(byKey.size() - 1);
  }
  w.points = std::move(byKey);

  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& prim = mesh.primitives[p];
    for (size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
      uint32_t c[3];
      for (int k = 0; k < 3; ++k) c[k] = weldOf[base[p] + prim.indices[i + size_t(k)]];
      const glm::dvec3 e1 = w.points[c[1]] - w.points[c[0]], e2 = w.points[c[2]] - w.points[c[0]];
      const glm::dvec3 n = glm::cross(e1, e2);
      const double len = glm::length(n);
      const double longest = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e2 - e1, e2 - e1)});
      const bool degenerate = c[0] == c[1] || c[1] == c[2] || c[0] == c[2] || !(len > 1e-9 * longest) || !(len > 0.0);
      w.corners.insert(w.corners.end(), {c[0], c[1], c[2]});
      w.primitive.push_back(uint32_t(p));
      w.firstIndex.push_back(uint32_t(i));
      w.normals.push_back(degenerate ? glm::dvec3(0.0) : n / len);
      w.areas.push_back(degenerate ? 0.0 : 0.5 * len);
      w.zeroAreaTriangles += degenerate ? 1 : 0;
    }
  }

  // Edges: (smaller point, larger point), the triangle, the edge, its direction.
  struct EdgeRef {
    uint64_t key;
    uint32_t tri;
    uint8_t edge;
    bool forward;
  };
  const size_t triangles = w.triangleCount();
  std::vector<EdgeRef> edges;
  edges.reserve(triangles * 3);
  for (size_t t = 0; t < triangles; ++t) {
    if (w.zeroArea(t)) continue;
    for (uint8_t k = 0; k < 3; ++k) {
      const uint32_t a = w.corners[3 * t + k], b = w.corners[3 * t + (k + 1) % 3];
      edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), uint32_t(t), k, a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeRef& a, const EdgeRef& b) {
    return std::tie(a.key, a.tri, a.edge) < std::tie(b.key, b.tri, b.edge);
  });
  w.neighbours.assign(triangles * 3, -1);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {
      const EdgeRef &a = edges[i], &b = edges[i + 1];
      if (a.forward != b.forward) {
        w.neighbours[3 * a.tri + a.edge] = int32_t(b.tri);
        w.neighbours[3 * b.tri + b.edge] = int32_t(a.tri);
      } else {
        ++w.flippedEdges;
      }
    } else if (j - i > 2) {
      ++w.nonManifoldEdges;
    }
    i = j;
  }
  return w;
}

}  // namespace glim::cook::unwrap
