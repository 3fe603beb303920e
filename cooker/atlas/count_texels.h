// How many lightmap texels an atlas gives, without building them: the texels that
// rasterizeTexels (cooker/texels) marks covered or conservative, by the same
// predicates — a texel whose centre lies in one of the instance's lightmap-UV
// triangles, or whose square overlaps one — one bit per page texel. The lightmap
// budget (cooker/plan, docs/bake.md "Density and probes") searches the density on
// this count; the back-face test, which only removes texels, is not run.
#pragma once

#include <cstddef>

#include "cooker/atlas/atlas.h"
#include "cooker/import/scene.h"

namespace glim::cook {

size_t countAtlasTexels(const Scene& scene, const AtlasLayout& atlas);

}  // namespace glim::cook
