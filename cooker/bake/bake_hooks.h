// What bakeLevels() lets a caller put between its stages and their work. cooker/distribute
// runs one bake as steps over a shared work directory with these (docs/distributed.md): it
// wraps the ray-tracing backend so that each capture call is served from the directory,
// computed as one shard of a step, or ends the process at a step boundary. Every hook may
// be empty; with none (or no BakeHooks at all) the bake is the plain single-process one.
// A hook may end the bake early by throwing: bakeLevels holds only values that unwind.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/radiance_capture.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/shadow/distance_field.h"
#include "platform/result.h"

namespace glim::cook {

struct BakeHooks {
  // Wraps the backend of one lighting bake (one per distinct atlas): every capture and shadow
  // ray of its texel, radiosity, distance-field and probe stages goes through what it returns.
  std::function<std::unique_ptr<RadianceCapture>(std::unique_ptr<RadianceCapture> backend, const AtlasLayout& atlas)>
      wrapCapture;
  // Called as the stages of a lighting bake begin ("texels", "radiosity", "probes"), and with
  // "pack" once every lighting bake is done, before the levels are assembled.
  std::function<void(const char* stage)> stageStarts;
  // Changes the lightmap bake's RadiosityOptions after the plan has set them: benchmarks use it
  // to keep an earlier rule as a row of the same run (the bytes are then that rule's).
  std::function<void(RadiosityOptions&)> adjustRadiosity;
  // RadiosityOptions::passStarts of the lightmap bake.
  std::function<void(int pass, const std::vector<glm::vec3>& lo, bool seesEmitters)> radiosityPassStarts;
  // The distance field: calls `bake` or supplies what an earlier call of it made.
  std::function<Result<ShadowDistanceField>(const std::function<Result<ShadowDistanceField>()>& bake)> distanceField;
};

}  // namespace glim::cook
