// Texture images: decoded to RGBA8 through stb_image inside tinygltf's image
// callback. A texture that cannot be decoded is a warning, never an error:
// its material falls back to the factor.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "cooker/import/import_context.h"

namespace glim::cook::detail {

struct ImageDecodeState {
  bool decode = true;                  // false: leave every image undecoded (ImportOptions::loadImages)
  std::vector<std::string> failures;   // "image 2: ..." for each image stb could not decode
};

// tinygltf::LoadImageDataFunction; user_data is an ImageDecodeState*.
bool decodeImageRgba8(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int reqWidth,
                      int reqHeight, const unsigned char* bytes, int size, void* userData);

// Scene::images from the model's images (same order); warns for each that is not decoded.
void importImages(const ImportContext& ctx, const ImageDecodeState& state);

}  // namespace glim::cook::detail
