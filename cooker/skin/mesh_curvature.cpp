#include "cooker/skin/mesh_curvature.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include <Eigen/Dense>

namespace glim::cook::skin {
namespace {

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    // Unsigned arithmetic: wrapping is defined.
    return size_t(uint64_t(k.x) * 73856093u ^ uint64_t(k.y) * 19349663u ^ uint64_t(k.z) * 83492791u);
  }
};

struct Welded {
  std::vector<uint32_t> remap;        // input vertex -> welded vertex
  std::vector<glm::dvec3> positions;  // per welded vertex
};

// Welds positions within `tolerance`: a grid of that cell size, searching the
// 27 cells around each point, in input order (deterministic). Cells count
// from `origin` (the bounds' minimum), so with tolerance >= 1e-6 x diagonal
// every key stays below ~1e6 and fits an int64.
Welded weldPositions(const std::vector<glm::vec3>& positions, const glm::dvec3& origin,
                     double tolerance) {
  Welded w;
  w.remap.resize(positions.size());
  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> grid;
  const double cell = std::max(tolerance, 1e-30);
  auto cellOf = [&](double v) { return int64_t(std::clamp(std::floor(v / cell), -4e15, 4e15)); };
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3 p(positions[i]);
    const glm::dvec3 q = p - origin;
    const CellKey key{cellOf(q.x), cellOf(q.y), cellOf(q.z)};
    int64_t found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
          if (it == grid.end()) continue;
          for (uint32_t id : it->second) {
            if (glm::length(w.positions[id] - p) <= tolerance) { found = id; break; }
          }
        }
    if (found < 0) {
      found = int64_t(w.positions.size());
      w.positions.push_back(p);
      grid[key].push_back(uint32_t(found));
    }
    w.remap[i] = uint32_t(found);
  }
  return w;
}

// One normal per welded vertex: the mean of the file's normals that were
// welded together, or, where there are none, the angle-weighted mean of the
// face normals (Thuermer & Wuethrich; unlike area weighting it does not
// depend on how a polygon was split into triangles). Faces wind CCW (glTF).
std::vector<glm::dvec3> weldedNormals(const Primitive& prim, const Welded& w,
                                      const std::vector<uint32_t>& triangles) {
  std::vector<glm::dvec3> fromFile(w.positions.size(), glm::dvec3(0.0));
  std::vector<glm::dvec3> fromFaces(w.positions.size(), glm::dvec3(0.0));
  for (size_t i = 0; i < prim.normals.size(); ++i) {
    const glm::dvec3 n(prim.normals[i]);
    const double len = glm::length(n);
    if (std::isfinite(len) && len > 0.0) fromFile[w.remap[i]] += n / len;
  }
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const glm::dvec3& a = w.positions[triangles[t]];
    const glm::dvec3& b = w.positions[triangles[t + 1]];
    const glm::dvec3& c = w.positions[triangles[t + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;
    const glm::dvec3* corner[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 e1 = *corner[(k + 1) % 3] - *corner[k];
      const glm::dvec3 e2 = *corner[(k + 2) % 3] - *corner[k];
      const double l1 = glm::length(e1), l2 = glm::length(e2);
      if (!(l1 > 0.0 && l2 > 0.0)) continue;
      const double angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0));
      fromFaces[triangles[t + k]] += (angle / len) * n;
    }
  }
  std::vector<glm::dvec3> out(w.positions.size(), glm::dvec3(0.0));
  for (size_t v = 0; v < out.size(); ++v) {
    const glm::dvec3 n = glm::length(fromFile[v]) > 1e-9 ? fromFile[v] : fromFaces[v];
    const double len = glm::length(n);
    if (len > 0.0 && std::isfinite(len)) out[v] = n / len;
  }
  return out;
}

// Mean curvature at one vertex from the normal curvatures of its edges,
// k_e = (n_j - n_i).(p_j - p_i) / |p_j - p_i|^2: least-squares fit of the
// second fundamental form k(d) = L d_u^2 + 2 M d_u d_v + N d_v^2 over the edge
// directions d in the tangent plane, H = (L + N) / 2. With fewer than three
// distinct directions (mod pi), the mean of the k_e.
struct EdgeSample {
  glm::dvec3 direction;
  double curvature;
  uint32_t neighbour;
};

double vertexMeanCurvature(const glm::dvec3& normal, const std::vector<EdgeSample>& edges,
                           bool& usedFallback) {
  usedFallback = false;
  double meanOfEdges = 0.0;
  for (const EdgeSample& e : edges) meanOfEdges += e.curvature;
  meanOfEdges /= double(edges.size());
  if (glm::length(normal) < 0.5 || edges.size() < 3) {
    usedFallback = true;
    return meanOfEdges;
  }
  const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(normal, helper));
  const glm::dvec3 v = glm::cross(normal, u);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  int rows = 0;
  for (const EdgeSample& e : edges) {
    glm::dvec3 t = e.direction - glm::dot(e.direction, normal) * normal;
    const double len = glm::length(t);
    if (len < 1e-6) continue;
    t /= len;
    const double a = glm::dot(t, u), b = glm::dot(t, v);
    const Eigen::Vector3d row(a * a, 2.0 * a * b, b * b);
    ata += row * row.transpose();
    atb += row * e.curvature;
    ++rows;
  }
  if (rows >= 3) {
    Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
    lu.setThreshold(1e-6);
    if (lu.rank() == 3) {
      const Eigen::Vector3d form = lu.solve(atb);
      if (form.allFinite()) return 0.5 * (form[0] + form[2]);
    }
  }
  usedFallback = true;
  return meanOfEdges;
}

}  // namespace

Result<MeshCurvature> estimateMeshCurvature(const Primitive& prim, const std::string& context,
                                            const CurvatureOptions& options) {
  const size_t n = prim.positions.size();
  if (!prim.normals.empty() && prim.normals.size() != n) {
    return makeError(context + ": " + std::to_string(prim.normals.size()) + " normals for " +
                     std::to_string(n) + " positions");
  }
  if (prim.indices.size() % 3 != 0) {
    return makeError(context + ": index count " + std::to_string(prim.indices.size()) +
                     " is not a multiple of 3");
  }
  Bounds bounds;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = prim.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return makeError(context + ": position " + std::to_string(i) + " is not finite");
    }
    bounds.extend(p);
  }
  for (size_t i = 0; i < prim.indices.size(); ++i) {
    if (prim.indices[i] >= n) {
      return makeError(context + ": index " + std::to_string(i) + " (" +
                       std::to_string(prim.indices[i]) + ") out of range for " +
                       std::to_string(n) + " vertices");
    }
  }

  MeshCurvature out;
  out.meanCurvature.assign(n, 0.0f);
  if (n == 0) return out;
  const double diagonal = glm::length(glm::dvec3(bounds.max) - glm::dvec3(bounds.min));
  const double weld = options.weldTolerance >= 0.0f ? double(options.weldTolerance) : 0.0;  // NaN -> 0
  const double tolerance = std::max(weld * diagonal, 1e-12);
  const Welded w = weldPositions(prim.positions, glm::dvec3(bounds.min), tolerance);
  out.weldedVertexCount = w.positions.size();

  std::vector<uint32_t> triangles;
  triangles.reserve(prim.indices.size());
  for (uint32_t i : prim.indices) triangles.push_back(w.remap[i]);
  const std::vector<glm::dvec3> normals = weldedNormals(prim, w, triangles);

  // Unique undirected edges of the welded mesh.
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = triangles[t + k], b = triangles[t + (k + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  std::vector<std::vector<EdgeSample>> perVertex(w.positions.size());
  for (const auto& [i, j] : edges) {
    const glm::dvec3 d = w.positions[j] - w.positions[i];
    const double len2 = glm::dot(d, d);
    if (len2 <= tolerance * tolerance || glm::length(normals[i]) < 0.5 ||
        glm::length(normals[j]) < 0.5) {
      ++out.degenerateEdgeCount;
      continue;
    }
    const double k = glm::dot(normals[j] - normals[i], d) / len2;
    perVertex[i].push_back({d, k, j});
    perVertex[j].push_back({-d, k, i});
  }

  std::vector<float> welded(w.positions.size(), 0.0f);
  for (size_t v = 0; v < welded.size(); ++v) {
    if (perVertex[v].empty()) {
      ++out.isolatedVertexCount;
      continue;
    }
    bool fallback = false;
    const double h = vertexMeanCurvature(normals[v], perVertex[v], fallback);
    if (fallback) ++out.fallbackVertexCount;
    welded[v] = std::isfinite(h) ? float(h) : 0.0f;
  }
  // Neighbour averaging (Jacobi: every pass reads the previous one), over the
  // edges the estimate used; vertices on no usable edge stay 0.
  std::vector<std::vector<uint32_t>> neighbours(w.positions.size());
  for (size_t v = 0; v < perVertex.size(); ++v) {
    for (const EdgeSample& e : perVertex[v]) neighbours[v].push_back(e.neighbour);
  }
  for (int pass = 0; pass < options.smoothingPasses; ++pass) {
    std::vector<float> next(welded.size(), 0.0f);
    for (size_t v = 0; v < welded.size(); ++v) {
      double sum = welded[v];
      for (uint32_t u : neighbours[v]) sum += welded[u];
      next[v] = float(sum / double(1 + neighbours[v].size()));
    }
    welded.swap(next);
  }
  for (size_t i = 0; i < n; ++i) out.meanCurvature[i] = welded[w.remap[i]];
  return out;
}

float skinCurvatureParameter(float meanCurvaturePerMetre, float curvatureScale) {
  const float inverseRadiusMm = std::abs(meanCurvaturePerMetre) * curvatureScale / 1000.0f;
  if (!std::isfinite(inverseRadiusMm)) return 0.0f;
  return std::clamp((inverseRadiusMm - 0.0625f) / (0.5f - 0.0625f), 0.0f, 1.0f);
}

Result<std::vector<float>> computeSkinCurvature(const Primitive& prim, const SkinParams& skin,
                                                const std::string& context,
                                                const CurvatureOptions& options) {
  Result<MeshCurvature> h = estimateMeshCurvature(prim, context, options);
  if (!h) return h.error();
  std::vector<float> c;
  c.reserve(h->meanCurvature.size());
  for (float k : h->meanCurvature) c.push_back(skinCurvatureParameter(k, skin.curvatureScale));
  return c;
}

}  // namespace glim::cook::skin
