// Lightmap texels: for every atlas texel, the world position and normals of the
// surface it stands for, and whether it is usable. Texels whose centre lies in a
// triangle are "covered"; texels on chart borders whose square overlaps a triangle
// but whose centre lies just outside get the nearest point on that triangle
// ("conservative"), so bilinear filtering at run time never reads an empty texel.
// Texels whose captures would see back faces (inside walls, under intersecting
// geometry) are marked invalid, as lightmapper.h's back-face test does; invalid and
// empty texels are filled by dilation after every pass.
#pragma once

#include <cstdint>
#include <algorithm>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "cooker/parallel/parallel_for.h"

namespace glim::cook {

enum class TexelState : uint8_t { Empty, Covered, Conservative, Invalid };

struct LightmapTexel {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};           // interpolated vertex normal, world space, unit
  glm::vec3 geometricNormal{0.0f};  // the triangle's, world space, unit
  int instance = -1;
  int primitive = -1;
  uint32_t triangle = 0;
  glm::vec3 barycentric{0.0f};      // of the triangle's three vertices, at this texel's point
  TexelState state = TexelState::Empty;
  bool valid() const { return state == TexelState::Covered || state == TexelState::Conservative; }
};

struct TexelPage {
  int size = 0;  // size × size texels, row-major, y down the page
  std::vector<LightmapTexel> texels;
};

struct TexelStats {
  size_t covered = 0, conservative = 0, invalid = 0, empty = 0;
  size_t valid() const { return covered + conservative; }
};

struct TexelSet {
  std::vector<TexelPage> pages;
  TexelStats stats() const;
};

// Rasterises every atlas entry's lightmap-UV triangles into its rectangle.
TexelSet rasterizeTexels(const Scene& scene, const AtlasLayout& atlas);

struct BackFaceOptions {
  int cubeResolution = 8;       // a coarse capture is enough to see walls
  float maxBackFaceShare = 0.1f;  // above this share of back-face hits, a texel is invalid
  float normalOffset = 1e-3f;
  int threads = 0;
};

// Marks texels that see too many back faces as invalid. Returns how many it marked.
size_t invalidateBackFacingTexels(TexelSet& texels, const RadianceCapture& capture, const BackFaceOptions& options);

// Fills invalid/empty texels from their valid 8-neighbours (mean), `passes` rings
// deep; `valid` grows with every pass. Deterministic (each pass reads the previous), and
// the same whatever `threads` (0 = all cores): a pass scans fixed 64-row chunks in parallel,
// each texel's mean from the previous pass's values, and writes them all afterwards.
template <class T>
void dilate(std::vector<T>& values, std::vector<uint8_t>& valid, int size, int passes, int threads = 1) {
  constexpr size_t kRows = 64;
  auto scan = [&](size_t y0, size_t y1) {  // a chunk's new texels
    std::vector<std::pair<size_t, T>> out;
    for (int y = int(y0); y < int(y1); ++y) {
      for (int x = 0; x < size; ++x) {
        size_t i = size_t(y) * size_t(size) + size_t(x);
        if (valid[i]) continue;
        T sum{};
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= size || ny >= size) continue;
            size_t j = size_t(ny) * size_t(size) + size_t(nx);
            if (!valid[j]) continue;
            sum += values[j];
            ++count;
          }
        }
        if (count > 0) out.emplace_back(i, sum * (1.0f / float(count)));
      }
    }
    return out;
  };
  for (int pass = 0; pass < passes; ++pass) {
    const auto filled = mapChunks(size_t(std::max(0, size)), kRows, threads, scan);  // in chunk order
    bool any = false;
    for (const auto& band : filled) {
      for (const auto& [i, v] : band) {
        values[i] = v;
        valid[i] = 1;
      }
      any |= !band.empty();
    }
    if (!any) break;
  }
}

}  // namespace glim::cook
