// Metallic-roughness materials with their five texture slots,
// KHR_materials_emissive_strength, KHR_texture_transform and extras.glim.skin.
#pragma once

#include "cooker/import/import_context.h"

namespace glim::cook::detail {

// Fills Scene::materials (same order as the glTF). Needs Scene::images filled first.
Status importMaterials(const ImportContext& ctx);

}  // namespace glim::cook::detail
