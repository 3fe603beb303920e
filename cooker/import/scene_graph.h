// The node hierarchy of the imported scene flattened to world space:
// mesh instances, KHR_lights_punctual lights, extras.glim.light shapes,
// named cameras, and the scene's own extras.glim.
#pragma once

#include "cooker/import/import_context.h"

namespace glim::cook::detail {

// Needs Scene::meshes filled first (lightmapped depends on the mesh's UVs).
Status importSceneGraph(const ImportContext& ctx);

}  // namespace glim::cook::detail
