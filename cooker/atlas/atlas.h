// The lightmap atlas: every lightmapped instance gets a rectangle of texels,
// sized by its world-space area × texel density, packed into square pages.
// An instance's lightmap UV (TEXCOORD_1) maps into its page as
// atlasUv = uv1 · scale + offset (page UV in [0, 1]).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct AtlasOptions {
  float texelsPerMeter = 4.0f;  // lightmap density (scene extras.glim.texelsPerMeter overrides the default)
  int maxPageSize = 1024;       // from the target
  int padding = 2;              // texels between the contents of neighbouring rectangles (≥ 2)
  int minRectSize = 4;          // smallest side of an instance's rectangle, in texels
};

struct AtlasEntry {
  int instance = -1;
  int page = 0;
  int x = 0, y = 0, width = 0, height = 0;  // the instance's texels (padding excluded)
  glm::vec2 scale{1.0f}, offset{0.0f};      // uv1 -> page UV
  float texelsPerMeter = 0.0f;              // achieved density (lower if it had to shrink)
};

struct AtlasLayout {
  int pageSize = 0;        // pages are pageSize × pageSize
  int pageCount = 0;
  std::vector<AtlasEntry> entries;   // one per lightmapped instance, in instance order
  std::vector<int> entryOfInstance;  // Scene::instances index -> entries index, -1 if not lightmapped
  double occupancy = 0.0;            // texels inside rectangles / texels in all pages
  std::vector<std::string> warnings;
};

Result<AtlasLayout> packAtlas(const Scene& scene, const AtlasOptions& options);

}  // namespace glim::cook
