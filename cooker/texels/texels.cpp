#include "cooker/texels/texels.h"

#include <algorithm>
#include <cmath>

#include "cooker/texels/page_buffer.h"

namespace glim::cook {

namespace {

// Closest point on triangle abc to p, as barycentric weights (Ericson, Real-Time
// Collision Detection §5.1.5), in 2D.
glm::dvec3 closestBarycentric(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  glm::dvec2 ab = b - a, ac = c - a, ap = p - a;
  double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  glm::dvec2 bp = p - b;
  double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  glm::dvec2 cp = p - c;
  double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  double denom = 1.0 / (va + vb + vc);
  double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// Separating-axis test: does the unit square at (x, y) overlap triangle abc?
bool squareOverlapsTriangle(double x, double y, const glm::dvec2 t[3]) {
  double minX = std::min({t[0].x, t[1].x, t[2].x}), maxX = std::max({t[0].x, t[1].x, t[2].x});
  double minY = std::min({t[0].y, t[1].y, t[2].y}), maxY = std::max({t[0].y, t[1].y, t[2].y});
  if (maxX < x || minX > x + 1 || maxY < y || minY > y + 1) return false;
  const glm::dvec2 corners[4] = {{x, y}, {x + 1, y}, {x, y + 1}, {x + 1, y + 1}};
  for (int e = 0; e < 3; ++e) {
    glm::dvec2 edge = t[(e + 1) % 3] - t[e];
    glm::dvec2 axis(-edge.y, edge.x);
    double third = glm::dot(axis, t[(e + 2) % 3] - t[e]);
    double sign = third >= 0 ? 1.0 : -1.0;
    bool allOutside = true;
    for (const auto& c : corners)
      if (sign * glm::dot(axis, c - t[e]) >= 0) { allOutside = false; break; }
    if (allOutside) return false;
  }
  return true;
}

}  // namespace

TexelStats TexelSet::stats() const {
  TexelStats s;
  for (const TexelPage& p : pages)
    for (const LightmapTexel& t : p.texels) {
      switch (t.state) {
        case TexelState::Covered: ++s.covered; break;
        case TexelState::Conservative: ++s.conservative; break;
        case TexelState::Invalid: ++s.invalid; break;
        case TexelState::Empty: ++s.empty; break;
      }
    }
  return s;
}

TexelSet rasterizeTexels(const Scene& scene, const AtlasLayout& atlas) {
  TexelSet set;
  set.pages.resize(size_t(atlas.pageCount));
  // Page-sized (64 bytes a texel): allocated on huge pages where the kernel offers them (page_buffer.h).
  for (TexelPage& p : set.pages) {
    p.size = atlas.pageSize;
    assignPageBuffer(p.texels, size_t(atlas.pageSize) * size_t(atlas.pageSize), LightmapTexel{});
  }
  // Squared UV distance of each conservative texel's nearest point; covered = -1.
  std::vector<std::vector<double>> best(set.pages.size());
  for (size_t i = 0; i < best.size(); ++i) assignPageBuffer(best[i], set.pages[i].texels.size(), 1e300);

  for (const AtlasEntry& e : atlas.entries) {
    const Instance& inst = scene.instances[size_t(e.instance)];
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    glm::dmat4 model(inst.transform);
    glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
    TexelPage& page = set.pages[size_t(e.page)];
    std::vector<double>& dist = best[size_t(e.page)];
    const double size = double(atlas.pageSize);
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const Primitive& prim = mesh.primitives[pi];
      const bool hasNormals = prim.normals.size() == prim.positions.size();
      for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
        const uint32_t idx[3] = {prim.indices[t], prim.indices[t + 1], prim.indices[t + 2]};
        glm::dvec2 uv[3];
        glm::dvec3 world[3], nrm[3];
        for (int k = 0; k < 3; ++k) {
          uv[k] = (glm::dvec2(prim.uv1[idx[k]]) * glm::dvec2(e.scale) + glm::dvec2(e.offset)) * size;
          world[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(prim.positions[idx[k]]), 1.0));
        }
        glm::dvec3 ng = glm::cross(world[1] - world[0], world[2] - world[0]);
        double ngLen = glm::length(ng);
        if (!(ngLen > 0.0)) continue;
        ng /= ngLen;
        for (int k = 0; k < 3; ++k) nrm[k] = hasNormals ? normalMatrix * glm::dvec3(prim.normals[idx[k]]) : ng;
        glm::dvec2 e1 = uv[1] - uv[0], e2 = uv[2] - uv[0];
        double area2 = e1.x * e2.y - e1.y * e2.x;
        if (std::fabs(area2) < 1e-12) continue;  // no UV area: nothing to rasterise

        int x0 = std::max(e.x, int(std::floor(std::min({uv[0].x, uv[1].x, uv[2].x}))) - 1);
        int x1 = std::min(e.x + e.width - 1, int(std::floor(std::max({uv[0].x, uv[1].x, uv[2].x}))) + 1);
        int y0 = std::max(e.y, int(std::floor(std::min({uv[0].y, uv[1].y, uv[2].y}))) - 1);
        int y1 = std::min(e.y + e.height - 1, int(std::floor(std::max({uv[0].y, uv[1].y, uv[2].y}))) + 1);
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            glm::dvec2 c(x + 0.5, y + 0.5);
            // Barycentrics of the centre.
            glm::dvec2 d = c - uv[0];
            double b1 = (d.x * e2.y - d.y * e2.x) / area2;
            double b2 = (e1.x * d.y - e1.y * d.x) / area2;
            glm::dvec3 bary(1.0 - b1 - b2, b1, b2);
            const double eps = -1e-9;
            bool inside = bary.x >= eps && bary.y >= eps && bary.z >= eps;
            double dist2 = 0.0;
            if (!inside) {
              if (!squareOverlapsTriangle(x, y, uv)) continue;
              bary = closestBarycentric(c, uv[0], uv[1], uv[2]);
              glm::dvec2 q = bary.x * uv[0] + bary.y * uv[1] + bary.z * uv[2];
              dist2 = glm::dot(q - c, q - c);
            }
            size_t i = size_t(y) * size_t(atlas.pageSize) + size_t(x);
            double key = inside ? -1.0 : dist2;
            if (!(key < dist[i])) continue;  // first covered triangle wins; else the nearest
            dist[i] = key;
            LightmapTexel& tx = page.texels[i];
            tx.position = glm::vec3(bary.x * world[0] + bary.y * world[1] + bary.z * world[2]);
            glm::dvec3 n = bary.x * nrm[0] + bary.y * nrm[1] + bary.z * nrm[2];
            double nLen = glm::length(n);
            tx.normal = glm::vec3(nLen > 0.0 ? n / nLen : ng);
            tx.geometricNormal = glm::vec3(ng);
            tx.instance = e.instance;
            tx.primitive = int(pi);
            tx.triangle = uint32_t(t / 3);
            tx.barycentric = glm::vec3(bary);
            tx.state = inside ? TexelState::Covered : TexelState::Conservative;
          }
        }
      }
    }
  }
  return set;
}

size_t invalidateBackFacingTexels(TexelSet& texels, const RadianceCapture& capture, const BackFaceOptions& options) {
  std::vector<CapturePoint> points;
  std::vector<LightmapTexel*> owners;
  for (TexelPage& p : texels.pages)
    for (LightmapTexel& t : p.texels)
      if (t.valid()) {
        points.push_back({t.position, t.geometricNormal, false});
        owners.push_back(&t);
      }
  CaptureOptions co;
  co.cubeResolution = options.cubeResolution;
  co.normalOffset = options.normalOffset;
  co.threads = options.threads;
  RadianceFn none = [](const SurfaceHit&, const glm::vec3&) { return glm::vec3(0.0f); };
  CaptureResult r = capture.capture(points, none, co);
  size_t marked = 0;
  for (size_t i = 0; i < owners.size(); ++i) {
    if (r.backFaceFraction[i] > options.maxBackFaceShare) {
      owners[i]->state = TexelState::Invalid;
      ++marked;
    }
  }
  return marked;
}

}  // namespace glim::cook
