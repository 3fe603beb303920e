// Turns a SampleScene into a tinygltf::Model: one buffer (written beside the
// .gltf as binUri), KHR_lights_punctual for the sun, extras.glim for glim's
// conventions (docs/gltf-conventions.md). With GeometryEncoding::Draco every
// primitive is a KHR_draco_mesh_compression payload and that extension is required.
#pragma once

#include <string>

#include <tiny_gltf.h>

#include "platform/result.h"
#include "samples/make_sample/sample_scene.h"

namespace glim::sample {

enum class GeometryEncoding { Plain, Draco };

inline constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

Result<tinygltf::Model> buildGltfModel(const SampleScene& scene, GeometryEncoding encoding,
                                       const std::string& binUri);

}  // namespace glim::sample
