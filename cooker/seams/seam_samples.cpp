#include "cooker/seams/seam_samples.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace glim::cook {

TexelFootprint bilinearFootprint(glm::dvec2 p, int pageSize) {
  TexelFootprint f;
  const double x = p.x - 0.5, y = p.y - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const int last = pageSize - 1;
  const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const int tx[4] = {0, 1, 0, 1}, ty[4] = {0, 0, 1, 1};
  for (int k = 0; k < 4; ++k) {
    if (!(w[k] > 0.0)) continue;
    const int cx = std::clamp(int(x0) + tx[k], 0, last), cy = std::clamp(int(y0) + ty[k], 0, last);
    const uint32_t texel = uint32_t(cy) * uint32_t(pageSize) + uint32_t(cx);
    int found = -1;  // clamping can fold two taps onto one texel
    for (int j = 0; j < f.count; ++j)
      if (f.texel[size_t(j)] == texel) found = j;
    if (found >= 0) {
      f.weight[size_t(found)] += float(w[k]);
    } else {
      f.texel[size_t(f.count)] = texel;
      f.weight[size_t(f.count)] = float(w[k]);
      ++f.count;
    }
  }
  return f;
}

SeamSamples sampleSeams(const Scene& scene, const AtlasLayout& atlas, const SeamSampleOptions& options) {
  SeamSamples out;
  std::map<int, MeshSeams> byMesh;  // meshes shared by several instances are searched once
  const double size = double(atlas.pageSize);
  for (const AtlasEntry& e : atlas.entries) {
    const Instance& inst = scene.instances[size_t(e.instance)];
    auto it = byMesh.find(inst.mesh);
    if (it == byMesh.end()) it = byMesh.emplace(inst.mesh, findMeshSeams(scene.meshes[size_t(inst.mesh)], options.edges)).first;
    const MeshSeams& seams = it->second;
    out.creases += seams.creases;
    out.nonManifold += seams.nonManifold;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(inst.transform)));
    size_t sampled = 0;
    for (const SeamEdge& edge : seams.edges) {
      glm::dvec2 a[2], b[2];  // each side's ends in page texels
      double longest = 0.0;
      for (int s = 0; s < 2; ++s) {
        a[s] = (glm::dvec2(edge.side[s].uv[0]) * glm::dvec2(e.scale) + glm::dvec2(e.offset)) * size;
        b[s] = (glm::dvec2(edge.side[s].uv[1]) * glm::dvec2(e.scale) + glm::dvec2(e.offset)) * size;
        longest = std::max(longest, glm::length(b[s] - a[s]));
      }
      if (!std::isfinite(longest)) continue;
      const int n = std::max(1, int(std::ceil(longest * options.samplesPerTexel)));
      for (int k = 0; k < n; ++k) {
        const double t = (double(k) + 0.5) / double(n);
        SeamSample sm;
        sm.page = e.page;
        sm.instance = e.instance;
        glm::dvec3 normal(0.0);
        for (int s = 0; s < 2; ++s) {
          sm.side[s] = bilinearFootprint(a[s] + t * (b[s] - a[s]), atlas.pageSize);
          normal += (1.0 - t) * glm::dvec3(edge.side[s].normal[0]) + t * glm::dvec3(edge.side[s].normal[1]);
        }
        normal = normalMatrix * normal;
        const double len = glm::length(normal);
        sm.normal = len > 0.0 ? glm::vec3(normal / len) : glm::vec3(0.0f, 1.0f, 0.0f);
        out.samples.push_back(sm);
      }
      ++sampled;
    }
    out.edges += sampled;
    out.instances += sampled > 0;
  }
  return out;
}

}  // namespace glim::cook
