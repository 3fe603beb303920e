#include "cooker/report/image_file.h"

#include <filesystem>

#include <OpenImageIO/imageio.h>

namespace glim::cook {

namespace {

Status write(const std::string& path, const std::string& ext, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
             const void* data) {
  const std::string tmp = path + ".tmp" + ext;
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) return makeError(path + ": cannot create an image writer: " + OIIO::geterror());
  if (!out->open(tmp, spec)) return makeError(path + ": " + out->geterror());
  bool ok = out->write_image(type, data);
  ok = out->close() && ok;
  std::error_code ec;
  if (!ok) {
    std::string err = out->geterror();
    std::filesystem::remove(tmp, ec);
    return makeError(path + ": " + err);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return makeError(path + ": rename failed: " + ec.message());
  }
  return {};
}

}  // namespace

Status writeExr(const std::string& path, int width, int height, int channels, const std::vector<float>& pixels,
                const std::vector<std::string>& channelNames) {
  if (pixels.size() != size_t(width) * size_t(height) * size_t(channels))
    return makeError(path + ": pixel count does not match " + std::to_string(width) + "x" + std::to_string(height));
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
  if (!channelNames.empty() && int(channelNames.size()) == channels) spec.channelnames = channelNames;
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  return write(path, ".exr", spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

Status writePng(const std::string& path, int width, int height, int channels, const std::vector<uint8_t>& pixels) {
  if (pixels.size() != size_t(width) * size_t(height) * size_t(channels))
    return makeError(path + ": pixel count does not match " + std::to_string(width) + "x" + std::to_string(height));
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  return write(path, ".png", spec, OIIO::TypeDesc::UINT8, pixels.data());
}

}  // namespace glim::cook
