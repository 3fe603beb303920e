#include "cooker/seams/seam_edges.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace glim::cook {

namespace {

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return size_t(h);
  }
};

// Every vertex of every primitive -> a welded point: the first point seen within `tol`
// (grid cells of side `tol`, the 27 around a vertex searched; lowest index wins).
std::vector<std::vector<uint32_t>> weldPositions(const Mesh& mesh, double tol, std::vector<glm::dvec3>& points) {
  std::vector<std::vector<uint32_t>> weld(mesh.primitives.size());
  const double cell = tol > 0.0 ? tol : 1.0;
  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> grid;
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& prim = mesh.primitives[p];
    weld[p].resize(prim.positions.size());
    for (size_t v = 0; v < prim.positions.size(); ++v) {
      const glm::dvec3 x(prim.positions[v]);
      const CellKey key{int64_t(std::floor(x.x / cell)), int64_t(std::floor(x.y / cell)), int64_t(std::floor(x.z / cell))};
      uint32_t best = UINT32_MAX;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
            if (it == grid.end()) continue;
            for (uint32_t id : it->second)
              if (id < best && glm::length(points[id] - x) <= tol) best = id;
          }
      if (best == UINT32_MAX) {
        best = uint32_t(points.size());
        points.push_back(x);
        grid[key].push_back(best);
      }
      weld[p][v] = best;
    }
  }
  return weld;
}

struct HalfEdge {
  uint32_t lo, hi;     // welded end points, lo < hi
  uint32_t primitive;
  uint32_t triangle;
  uint32_t corner;     // the edge runs from corner k to corner k+1
  bool operator<(const HalfEdge& o) const {
    return std::tie(lo, hi, primitive, triangle, corner) < std::tie(o.lo, o.hi, o.primitive, o.triangle, o.corner);
  }
};

glm::vec3 triangleNormal(const Primitive& p, uint32_t t) {
  const glm::vec3 a = p.positions[p.indices[3 * t]], b = p.positions[p.indices[3 * t + 1]],
                  c = p.positions[p.indices[3 * t + 2]];
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

// The side of `h` with its attributes at the welded ends lo (end 0) and hi (end 1).
SeamEdgeSide sideOf(const Mesh& mesh, const HalfEdge& h, const std::vector<std::vector<uint32_t>>& weld) {
  const Primitive& p = mesh.primitives[h.primitive];
  uint32_t a = p.indices[3 * h.triangle + h.corner], b = p.indices[3 * h.triangle + (h.corner + 1) % 3];
  if (weld[h.primitive][a] != h.lo) std::swap(a, b);
  SeamEdgeSide s;
  s.primitive = int(h.primitive);
  s.triangle = h.triangle;
  const bool vertexNormals = p.normals.size() == p.positions.size();
  const glm::vec3 flat = triangleNormal(p, h.triangle);
  const uint32_t ends[2] = {a, b};
  for (int e = 0; e < 2; ++e) {
    s.uv[e] = p.uv1[ends[e]];
    glm::vec3 n = vertexNormals ? p.normals[ends[e]] : flat;
    const float len = glm::length(n);
    s.normal[e] = len > 0.0f && std::isfinite(len) ? n / len : flat;
  }
  return s;
}

}  // namespace

MeshSeams findMeshSeams(const Mesh& mesh, const SeamEdgeOptions& options) {
  MeshSeams out;
  if (!mesh.hasLightmapUV()) return out;
  Bounds box;
  for (const Primitive& p : mesh.primitives)
    for (const glm::vec3& x : p.positions) box.extend(x);
  if (box.empty) return out;
  const double diagonal = glm::length(glm::dvec3(box.max) - glm::dvec3(box.min));
  std::vector<glm::dvec3> points;
  const auto weld = weldPositions(mesh, options.weldTolerance * diagonal, points);

  std::vector<HalfEdge> half;
  for (uint32_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& prim = mesh.primitives[p];
    for (uint32_t t = 0; 3 * t + 2 < prim.indices.size(); ++t) {
      const uint32_t w[3] = {weld[p][prim.indices[3 * t]], weld[p][prim.indices[3 * t + 1]], weld[p][prim.indices[3 * t + 2]]};
      if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;  // collapsed by the weld
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t a = w[k], b = w[(k + 1) % 3];
        half.push_back({std::min(a, b), std::max(a, b), p, t, k});
      }
    }
  }
  std::sort(half.begin(), half.end());

  const double minCos = std::cos(options.maxNormalAngleDegrees * 3.14159265358979323846 / 180.0);
  for (size_t i = 0; i < half.size();) {
    size_t j = i + 1;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    const size_t count = j - i;
    if (count > 2) {
      ++out.nonManifold;
    } else if (count == 2 && !(half[i].primitive == half[i + 1].primitive && half[i].triangle == half[i + 1].triangle)) {
      SeamEdge e;
      e.side[0] = sideOf(mesh, half[i], weld);
      e.side[1] = sideOf(mesh, half[i + 1], weld);
      bool seam = false, smooth = true;
      for (int end = 0; end < 2; ++end) {
        seam |= glm::length(glm::dvec2(e.side[0].uv[end]) - glm::dvec2(e.side[1].uv[end])) > options.uvTolerance;
        smooth &= double(glm::dot(e.side[0].normal[end], e.side[1].normal[end])) >= minCos;
      }
      if (seam && !smooth) {
        ++out.creases;
      } else if (seam) {
        e.position[0] = glm::vec3(points[half[i].lo]);
        e.position[1] = glm::vec3(points[half[i].hi]);
        out.edges.push_back(e);
      }
    }
    i = j;
  }
  return out;
}

}  // namespace glim::cook
