#include "samples/make_sample/gltf_writer.h"

#include <system_error>

#include <unistd.h>

namespace glim::sample {

namespace fs = std::filesystem;

Status writeGltfFiles(const tinygltf::Model& model, const fs::path& gltfPath) {
  const fs::path dir = gltfPath.parent_path().empty() ? fs::path(".") : gltfPath.parent_path();
  const std::string where = gltfPath.string() + ": ";
  if (model.buffers.size() != 1 || model.buffers[0].uri.empty()) {
    return makeError(where + "buffers: expected one buffer with a .bin uri");
  }
  const std::string binName = model.buffers[0].uri;

  // The pid keeps two generators writing into one folder out of each other's way.
  const fs::path staging = dir / ("." + gltfPath.filename().string() + ".tmp-" + std::to_string(getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  if (!fs::create_directories(staging, ec) || ec) {
    return makeError(where + "cannot create staging folder " + staging.string() + ": " + ec.message());
  }
  auto fail = [&](const std::string& message) -> Status {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    return makeError(where + message);
  };

  tinygltf::TinyGLTF writer;
  const fs::path stagedGltf = staging / gltfPath.filename();
  if (!writer.WriteGltfSceneToFile(&model, stagedGltf.string(), /*embedImages=*/false,
                                   /*embedBuffers=*/false, /*prettyPrint=*/true, /*writeBinary=*/false)) {
    return fail("writing failed (disk full or folder not writable?)");
  }
  // The .bin first: a .gltf under its final name always finds its buffer.
  fs::rename(staging / binName, dir / binName, ec);
  if (ec) return fail("cannot move " + binName + " into place: " + ec.message());
  fs::rename(stagedGltf, gltfPath, ec);
  if (ec) return fail("cannot move into place: " + ec.message());
  fs::remove_all(staging, ec);
  return {};
}

}  // namespace glim::sample
