// The level's SHDW record from the static-shadow bake: what the runtime needs to read the
// DF channel back (square size, edge value) plus the settings, recorded for the report.
#pragma once

#include "cooker/shadow/distance_field.h"
#include "cooker/shadow/shadow_map.h"
#include "runtime/format/level.h"
#include "runtime/math/static_shadow.h"

namespace glim::cook {

// Fills the DF fields of `record` (packScene already set the sun's colour and intensity)
// and the sun direction the map was rendered along.
inline void describeStaticShadow(format::StaticShadow& record, const ShadowMap& map,
                                 const DistanceFieldOptions& options) {
  record.sunDirection = {map.direction.x, map.direction.y, map.direction.z};
  record.dfSquareSize = options.squareSize;
  record.dfGridSamples = uint32_t(options.gridSamples);
  record.shadowMapSize = uint32_t(map.size);
  record.dfEdge = math::kStaticShadowEdge;
}

}  // namespace glim::cook
