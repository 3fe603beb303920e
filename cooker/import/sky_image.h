// The equirectangular sky image named by extras.glim.sky.image, read through
// OpenImageIO (HDR, EXR, PNG, ...) as linear float RGB.
#pragma once

#include <string>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook::detail {

// Fills sky.imageWidth/imageHeight/imageRgb from `path`; the error says why it could not.
Status loadSkyImage(const std::string& path, Sky& sky);

}  // namespace glim::cook::detail
