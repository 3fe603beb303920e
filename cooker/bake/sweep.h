// What accuracy costs in time, on the user's own scene (glimcook sweep, docs/accuracy-vs-time.md):
// bake every combination of the varied options, time each, and measure its error against a
// reference bake far above `high` (cached in the sweep's directory). Metrics:
//   rmse, max    irradiance luma of the float solution (or, with encoding=8bit, the decoded
//                level) at every covered reference texel (its centre on the surface), looked up through the setting's own
//                atlas at the same surface point (instance + lightmap UV), RMS and largest
//                difference relative to the reference's mean;
//   shadow_edge  texels of the static shadow classified lit/shadowed differently from the
//                reference (its DF from rays), per reference edge texel: the mean displacement
//                of the shadow edge, in texels;
//   probe_rmse   irradiance of the probe volume at held-out points (the reference grid's cell
//                centres, 6 axis directions) against a capture at those points, relative to
//                the mean.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"
#include "cooker/report/sweep_report.h"
#include "platform/result.h"

namespace glim::cook {

struct SweepKnob {
  std::string name;                 // a bake option's name ("cube-res"), or "encoding" (float|8bit)
  std::vector<std::string> values;  // flags take on|off
};

struct ReferenceBake {
  std::string key;  // what it was baked from: scene content and options (hex)
  struct Texel {
    int instance = -1;
    glm::vec2 uv1{0.0f};
    glm::vec3 normal{0.0f};
    float luma = 0.0f;    // irradiance luma along the normal
    float df = -1.0f;     // static-shadow DF value in [0, 1]; negative: no static shadow
    uint8_t edge = 0;     // 1 where a 4-neighbour has the other lit/shadow class
  };
  std::vector<Texel> texels;
  struct ProbePoint {
    glm::vec3 position{0.0f};
    float luma[6] = {0, 0, 0, 0, 0, 0};  // irradiance luma along +x, -x, +y, -y, +z, -z
  };
  std::vector<ProbePoint> probes;
  double seconds = 0.0;
  uint64_t rays = 0;
};

// The options of the reference bake: `base` at high quality with cube-res `cubeRes`, every
// texel captured, bounces auto to 1e-5 (unless `base` gives a bounce count: that is kept),
// the static shadow's DF from rays, and a seed of its own (independent noise).
BakeOptions referenceOptions(const BakeOptions& base, int cubeRes);
Result<ReferenceBake> bakeReference(const Scene& scene, const BakeOptions& referenceOptions, const std::string& key);
Status saveReference(const ReferenceBake& ref, const std::string& path);
Result<ReferenceBake> loadReference(const std::string& path);

struct SweepOptions {
  BakeOptions base;
  std::vector<SweepKnob> knobs;     // the settings are their Cartesian product
  std::string outDir;
  std::string referenceFile;        // "" = bake (or reuse) DIR/reference.bin
  int referenceCubeRes = 128;
  std::string sceneKey;             // content hash of the scene's files; "" = not cached
  std::function<void(const std::string& line)> progress;
};

struct SweepResult {
  std::vector<SweepRow> rows;       // the reference first (reference = true), then every setting
  bool referenceReused = false;
};

Result<SweepResult> runSweep(const Scene& scene, const SweepOptions& options);

// FNV-1a 64 of the glTF file and the files beside it that it may reference (.bin, images),
// as 16 hex digits: the reference cache's key with the options.
Result<std::string> sceneContentKey(const std::string& scenePath);

}  // namespace glim::cook
