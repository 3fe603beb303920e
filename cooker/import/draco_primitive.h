// KHR_draco_mesh_compression: decodes one primitive's Draco bufferView into
// vertex streams, checking what tinygltf's own decoder does not (attribute
// ids present, component counts, face indices in range).
#pragma once

#include <string>

#include "cooker/import/geometry.h"

namespace glim::cook::detail {

Result<VertexStreams> decodeDracoPrimitive(const ImportContext& ctx, const DracoExtension& ext,
                                           const std::string& element);

}  // namespace glim::cook::detail
