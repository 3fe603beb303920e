// The irradiance-volume bake (docs/probes.md): place the grids, capture each probe's
// full sphere of incoming radiance with the final accumulated lighting, mark the
// probes that sit inside geometry invalid, and give each a static sun visibility.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "cooker/probes/probe_grid.h"
#include "platform/result.h"
#include "runtime/math/sh.h"

namespace glim::cook {

// Static sun visibility at a world position, in [0, 1] (1 = lit). Called from one
// thread, probe by probe in index order; values are clamped, NaN counts as lit.
// Empty = a ray towards the sun per probe (traceSunVisibility).
using SunVisibilityFn = std::function<float(const glm::vec3& position)>;

struct ProbeBakeOptions {
  ProbePlacementOptions placement;
  int cubeResolution = 32;          // capture of the lighting, texels per cube face edge
  int validityCubeResolution = 8;   // capture that counts back faces (coarse: walls are large)
  float maxBackFaceShare = 0.1f;    // above this solid-angle share of back faces, a probe is invalid
  // A probe inside geometry is first looked for a place nearby, up to this share of its
  // grid's spacing away, where it sees few enough back faces; captured there, it stays at its
  // lattice point in the level (docs/probes.md "Validity"). 0: no push-out.
  float maxPushOut = 0.9f;
  bool jitter = false;
  uint32_t seed = 1;
  int threads = 0;                  // 0 = all cores; the result does not depend on it
  float normalOffset = 0.0f;        // capture ray origin offset (m); 0 = defaultNormalOffset(scene)
  // (probes done, probes in all) over the lighting capture; may be empty.
  std::function<void(size_t, size_t)> progress;
};

struct BakedProbeGrid {
  ProbeGridLayout layout;
  std::vector<math::Sh1Rgb> sh;       // incoming radiance per probe, x fastest
  std::vector<uint8_t> valid;         // 1 = outside geometry
  std::vector<float> shadow;          // sun visibility in [0, 1]
  std::vector<float> backFaceShare;   // solid-angle share of single-sided back faces seen
  std::vector<glm::vec3> offset;      // where the probe was captured, from its lattice point (0: there)
};

struct ProbeBake {
  std::vector<BakedProbeGrid> grids;
  size_t probes = 0;
  size_t invalidProbes = 0;
  size_t movedProbes = 0;      // pushed out of geometry: valid, captured off their lattice point
  size_t shadowedProbes = 0;   // sun visibility below 0.5
  uint64_t rays = 0;
  double seconds = 0.0;
  std::vector<std::string> notes;
  std::vector<std::string> warnings;
};

// `finalRadiance` is what the captures see (radiosity.h finalRadiance() after the
// lightmap bake); `capture` must have been built from `scene`. No probes (nothing to
// light, no volume) is a success with no grids and a note saying why.
Result<ProbeBake> bakeProbes(const Scene& scene, const RadianceCapture& capture, const RadianceFn& finalRadiance,
                             const SunVisibilityFn& sunVisibility, const ProbeBakeOptions& options);

// The default sun test: 1 where a ray from the position towards the scene's sun is
// unblocked, else 0; all 1 when the scene has no sun.
std::vector<float> traceSunVisibility(const Scene& scene, const RadianceCapture& capture,
                                      const std::vector<glm::vec3>& positions, float offset, int threads);

}  // namespace glim::cook
