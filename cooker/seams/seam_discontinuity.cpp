#include "cooker/seams/seam_discontinuity.h"

#include <algorithm>
#include <cmath>

#include "runtime/math/lightmap_codec.h"

namespace glim::cook {

namespace {

math::LightmapTexel8 texelBytes(const format::LightmapPage& page, size_t i) {
  math::LightmapTexel8 t;
  for (size_t c = 0; c < 4; ++c) {
    t.a[c] = page.image0[i * 4 + c];
    t.b[c] = page.image1[i * 4 + c];
  }
  return t;
}

}  // namespace

SeamPairNormals seamPairNormals(const glm::vec3& normal) {
  const glm::vec3 other = std::fabs(normal.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t = glm::normalize(glm::cross(normal, other)), b = glm::cross(normal, t);
  return {{normal, glm::normalize(normal + t), glm::normalize(normal - t), glm::normalize(normal + b),
           glm::normalize(normal - b)}};
}

glm::vec3 decodedIrradianceRange(const std::vector<format::LightmapPage>& pages, float maxLuma, const TexelSet& texels) {
  glm::vec3 range(0.0f);
  for (size_t pg = 0; pg < pages.size() && pg < texels.pages.size(); ++pg)
    for (size_t i = 0; i < texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = texels.pages[pg].texels[i];
      if (!t.valid()) continue;
      const glm::vec3 e = math::lightmapIrradiance(math::decodeLightmapTexel(texelBytes(pages[pg], i), maxLuma), t.normal);
      range = glm::max(range, e);
    }
  return range;
}

glm::vec3 decodedIrradianceAt(const format::LightmapPage& page, const TexelFootprint& f, float maxLuma,
                              const glm::vec3& normal) {
  glm::vec4 a(0.0f), b(0.0f);
  for (int k = 0; k < f.count; ++k) {
    const size_t i = f.texel[size_t(k)];
    const float w = f.weight[size_t(k)];
    for (int c = 0; c < 4; ++c) {
      a[c] += w * math::decodeUnorm8(page.image0[i * 4 + size_t(c)]);
      b[c] += w * math::decodeUnorm8(page.image1[i * 4 + size_t(c)]);
    }
  }
  return math::lightmapIrradiance(math::decodeFilteredLightmapTexel(a, b, maxLuma), normal);
}

SeamDiscontinuity measureSeamDiscontinuity(const SeamSamples& seams, const std::vector<format::LightmapPage>& pages,
                                           float maxLuma, const glm::vec3& range,
                                           const std::vector<std::vector<uint8_t>>& hasLighting) {
  SeamDiscontinuity d;
  double sum = 0.0;
  for (const SeamSample& s : seams.samples) {
    if (size_t(s.page) >= pages.size() || size_t(s.page) >= hasLighting.size()) continue;
    bool lit = true;
    for (const TexelFootprint& f : s.side)
      for (int k = 0; k < f.count; ++k) lit &= hasLighting[size_t(s.page)][f.texel[size_t(k)]] != 0;
    if (!lit) continue;
    const format::LightmapPage& page = pages[size_t(s.page)];
    const SeamPairNormals normals = seamPairNormals(s.normal);
    for (int k = 0; k < 5; ++k) {
      const glm::vec3 gap = glm::abs(decodedIrradianceAt(page, s.side[0], maxLuma, normals.n[k]) -
                                     decodedIrradianceAt(page, s.side[1], maxLuma, normals.n[k]));
      double worst = 0.0;
      for (int c = 0; c < 3; ++c)
        if (range[c] > 0.0f) worst = std::max(worst, double(gap[c]) / double(range[c]));
      if (k > 0) {
        d.maxTilted = std::max(d.maxTilted, worst);
        continue;
      }
      d.max = std::max(d.max, worst);
      d.visible += worst > 1.0 / 255.0;
      sum += worst;
    }
    ++d.pairs;
  }
  d.mean = d.pairs ? sum / double(d.pairs) : 0.0;
  return d;
}

}  // namespace glim::cook
