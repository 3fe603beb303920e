// The CPU capture backend: one ray per cube texel through Embree, parallel over
// points, bit-identical whatever the thread count (each point's sum is its own,
// accumulated in double in a fixed order; jitter is seeded per point and texel).
#pragma once

#include <memory>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct EmbreeSceneOptions {
  bool includeDynamic = false;      // dynamic objects are normally invisible to the bake
  bool includeShapeLights = true;   // sphere/box static lights as emissive shapes
  // A mesh placed by several included instances becomes one Embree sub-scene (object space)
  // that each of them references through its transform (RTC_GEOMETRY_TYPE_INSTANCE): its
  // triangles and BVH are stored once. Off: every instance's triangles in world space.
  bool instancing = true;
};

// Builds the ray-tracing scene from the static geometry of `scene` (kept by reference:
// the Scene must outlive the capture).
Result<std::unique_ptr<RadianceCapture>> makeEmbreeCapture(const Scene& scene,
                                                            const EmbreeSceneOptions& options = {});

}  // namespace glim::cook
