#include "cooker/import/sky_image.h"

#include <cmath>

#include <OpenImageIO/imageio.h>

namespace glim::cook::detail {

Status loadSkyImage(const std::string& path, Sky& sky) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return makeError("cannot open '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || (long long)spec.width * spec.height > 16384LL * 8192LL)
    return makeError("'" + path + "': unusable size " + std::to_string(spec.width) + "x" + std::to_string(spec.height));
  std::vector<float> pixels(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
    return makeError("cannot read '" + path + "': " + in->geterror());
  // Radiance is linear: 8-bit images are stored sRGB-encoded, HDR/EXR linear already.
  const bool srgb = spec.get_string_attribute("oiio:ColorSpace") == "sRGB";
  if (srgb)
    for (float& v : pixels) v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  sky.imageWidth = spec.width;
  sky.imageHeight = spec.height;
  sky.imageRgb.resize(size_t(spec.width) * size_t(spec.height) * 3);
  const size_t nc = size_t(spec.nchannels);
  for (size_t p = 0; p < size_t(spec.width) * size_t(spec.height); ++p)
    for (size_t c = 0; c < 3; ++c) sky.imageRgb[p * 3 + c] = pixels[p * nc + (nc >= 3 ? c : 0)];
  return {};
}

}  // namespace glim::cook::detail
