#include "cooker/import/image_decode.h"

#include <stb_image.h>

namespace glim::cook::detail {
namespace {

// 8192 x 8192 RGBA8 is 256 MiB: larger than any texture a mobile level ships,
// and the cap that keeps a forged image header from exhausting memory.
constexpr long long kMaxPixels = 8192LL * 8192LL;

}  // namespace

bool decodeImageRgba8(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void* userData) {
  auto* state = static_cast<ImageDecodeState*>(userData);
  image->image.clear();
  image->width = image->height = 0;
  if (!state->decode) return true;
  const std::string el = "image " + std::to_string(index);
  int w = 0, h = 0, comp = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
    state->failures.push_back(el + ": not a decodable image (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "empty") + ")");
    return true;
  }
  if (w <= 0 || h <= 0 || (long long)w * h > kMaxPixels) {
    state->failures.push_back(el + ": " + std::to_string(w) + "x" + std::to_string(h) + " is too large");
    return true;
  }
  unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
  if (!pixels) {
    state->failures.push_back(el + ": decode failed (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "?") + ")");
    return true;
  }
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return true;
}

void importImages(const ImportContext& ctx, const ImageDecodeState& state) {
  for (const auto& f : state.failures) ctx.warn(f.substr(0, f.find(':')), f.substr(f.find(':') + 2) + "; materials use their factors");
  const auto& model = *ctx.model;
  for (size_t i = 0; i < model.images.size(); ++i) {
    const auto& gi = model.images[i];
    Image im;
    im.name = gi.name;
    im.uri = gi.uri.rfind("data:", 0) == 0 ? "" : gi.uri;
    if (gi.width > 0 && gi.height > 0 && gi.image.size() == size_t(gi.width) * size_t(gi.height) * 4) {
      im.width = gi.width;
      im.height = gi.height;
      im.rgba = gi.image;
    } else if (state.decode && gi.image.empty()) {
      bool reported = false;
      for (const auto& f : state.failures) reported |= f.rfind("image " + std::to_string(i) + ":", 0) == 0;
      // tinygltf itself skips external files it cannot read; say so here.
      if (!reported) ctx.warn("image " + std::to_string(i), "'" + gi.uri + "' could not be read; materials use their factors");
    }
    ctx.scene->images.push_back(std::move(im));
  }
}

}  // namespace glim::cook::detail
