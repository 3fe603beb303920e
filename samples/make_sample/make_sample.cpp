#include "samples/make_sample/make_sample.h"

#include <system_error>

#include "samples/make_sample/courtyard.h"
#include "samples/make_sample/gltf_model.h"
#include "samples/make_sample/gltf_writer.h"

namespace glim::sample {

std::vector<std::string> sampleNames() { return {"courtyard"}; }

Result<std::vector<std::filesystem::path>> writeSample(const std::string& name, const std::filesystem::path& dir) {
  if (name != "courtyard") return makeError("unknown sample '" + name + "' (known: courtyard)");
  const SampleScene scene = buildCourtyard();

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir.string() + ": cannot create output folder: " + ec.message());

  std::vector<std::filesystem::path> written;
  const struct {
    GeometryEncoding encoding;
    std::string stem;
  } variants[] = {{GeometryEncoding::Plain, name}, {GeometryEncoding::Draco, name + "-draco"}};
  for (const auto& variant : variants) {
    const std::filesystem::path path = dir / (variant.stem + ".gltf");
    auto model = buildGltfModel(scene, variant.encoding, variant.stem + ".bin");
    if (!model) return makeError(path.string() + ": " + model.message());
    if (Status status = writeGltfFiles(*model, path); !status) return status.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace glim::sample
