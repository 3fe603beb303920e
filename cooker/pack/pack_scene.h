// cook::Scene -> format::Level for one target, without baked lighting: meshes
// quantised (and split where the target has only 16-bit indices), textures
// mip-chained and sized for the target, materials, instances, cameras and the
// sun flattened, and the sky prefiltered into the environment (cooker/envmap)
// when the scene has one. The meta section records what was not baked and why.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/import/scene.h"
#include "cooker/pack/quantise_primitive.h"
#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::pack {

struct PackOptions {
  format::Target target = format::Target::Pc;
  float positionErrorBound = 0.0005f;  // metres, see QuantiseOptions
  // Where the target lacks 32-bit indices: split primitives over 65535 vertices
  // (true) or refuse them with an error naming the mesh (false).
  bool splitLargePrimitives = true;
  // The sky environment (ENVM), cooked when the scene has a sky. size 0: the target
  // profile's environmentSize.
  uint32_t environmentSize = 0;
  uint32_t environmentSamples = 2048;  // GGX importance samples per texel of the rough levels
  int threads = 0;                     // 0: all cores; the output does not depend on it
  // What the bake plan (cooker/plan) leaves out: the sky's ENVM section and the skin data
  // (SKIN records, LUT, curvature attribute; skin materials then shade as plain ones).
  bool environment = true;
  bool skin = true;
};

// `levelInstanceOf`, when given, receives for every Scene::instances index the index of
// its format::Level instance, or format::kNone where the instance was dropped.
Result<format::Level> packScene(const cook::Scene& scene, const PackOptions& options,
                                std::vector<uint32_t>* levelInstanceOf = nullptr);

}  // namespace glim::pack
