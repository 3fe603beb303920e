// Metals in the radiosity passes (docs/bake.md "Metals"): small environment captures over each
// metallic instance every pass, prefiltered with the GGX lobe like the sky's ENVM section
// (cooker/envmap/prefilter_sky.h), so that what a ray hitting a metal returns in pass k is its
// specular reflection of the light that arrived there in pass k−1, not a Lambertian response.
//
// Per region of an instance: the captures sit on a grid over the bounds of the instance's
// metallic primitives, one per `probeSpacing` metres along each axis (at least 1, at most
// `maxProbesPerAxis`; a small metal has one, at its centre), and a hit blends the 8 (or, on a
// flat metal, 4) around it trilinearly. A capture passes through the instance's own back faces,
// so that from inside a closed metal object it sees out (a solid reflects its surroundings),
// while the front faces of a room-like or concave metal stay visible (it reflects itself). A hit at p reads the environment box-projected (parallax-corrected against
// the static scene's bounds, Lagarde 2012): the lookup direction runs from the capture centre
// to where the reflected ray from p leaves the box, so a large flat metal (a floor) reflects
// the walls where they are rather than as seen from its centre.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/radiance_capture.h"
#include "cooker/envmap/prefilter_sky.h"
#include "cooker/import/scene.h"
#include "runtime/format/level.h"

namespace glim::cook {

// What the radiosity's metals treatment is applied to: static materials with metallicFactor > 0.5
// (the bake plan's Effect::Metals rule). Glossy dielectrics stay Lambertian.
bool isMetallicMaterial(const Material& m);

struct MetalEnvironmentOptions {
  int captureSize = 64;       // octahedral directions per side of the raw capture (captureSize² rays)
  uint32_t size = 32;         // texels per side of a prefiltered level
  // Denser at low roughness than the sky's ladder: a glossy metal reads a level near its own lobe
  // rather than a mix of a mirror and a much wider one (the format allows 8 levels).
  std::vector<float> roughness = {0.0f, 0.1f, 0.2f, 0.3f, 0.45f, 0.6f, 0.8f, 1.0f};
  uint32_t ggxSamples = 128;  // importance samples per texel of each level above 0
  float wideRoughness = 0.45f;  // levels from this roughness on sample a box-filtered capture
  int blurDivisor = 4;          // ... captureSize / blurDivisor texels per side
  int threads = 0;
  float normalOffset = 1e-3f;
  float probeSpacing = 1.0f;   // metres between a metal's captures along each axis
  int maxProbesPerAxis = 4;
};

class MetalEnvironments {
 public:
  MetalEnvironments(const Scene& scene, const MetalEnvironmentOptions& options);

  bool empty() const { return probes_.empty(); }
  size_t probeCount() const { return probes_.size(); }
  size_t instanceCount() const { return grids_.size(); }
  // The capture grid of an instance, -1 when the instance has no metallic primitive.
  int gridOf(int instance) const;
  // Is primitive `primitive` of instance `instance` metallic?
  bool metallic(int instance, int primitive) const;
  glm::vec3 centre(int probe) const { return probes_[size_t(probe)].centre; }

  // Captures every probe's environment with `radiance` (what a pass's captures see at hits)
  // and makes it the one reflected() reads; adds it to the total (finalReflected).
  // Deterministic for any thread count. Returns the rays traced (0 when the backend cannot
  // trace single rays: then every reflection stays black and `supported()` is false).
  // The analytic lights, which no ray sees, as delta lights seen from each capture (one list
  // per probe, or empty; envmap::DeltaLight): `nearLights` (point/spot) join the captured
  // environment and are box-projected with it; `farLights` (the sun) go into a second,
  // distant environment read along the reflected direction itself — at infinity, a
  // box projection would move the sun's reflection by the hit's offset from the capture.
  uint64_t capture(const RadianceCapture& backend, const RadianceFn& radiance,
                   const std::vector<std::vector<envmap::DeltaLight>>& nearLights = {},
                   const std::vector<std::vector<envmap::DeltaLight>>& farLights = {});
  std::vector<glm::vec3> probeCentres() const;
  int instanceOfProbe(size_t probe) const { return probes_[probe].instance; }
  bool supported() const { return supported_; }
  bool hasCurrent() const { return hasCurrent_; }

  // Prefiltered radiance reflected at `position` of the instance's surface along `dir`
  // (the specular dominant direction) for a GGX roughness, blended from the grid's captures
  // around it: the last captures', or the sum of every pass's (`total`, for the captures after
  // the bake).
  glm::vec3 reflected(int grid, const glm::vec3& position, const glm::vec3& dir, float roughness, bool total) const;

  // The box-projected lookup direction (exposed for the tests).
  glm::vec3 lookupDirection(int probe, const glm::vec3& position, const glm::vec3& dir) const;

 private:
  struct Grid {
    int instance = -1;
    glm::ivec3 count{1};          // captures along x, y, z
    glm::vec3 lo{0.0f}, hi{0.0f};  // the metal's bounds
    size_t first = 0;             // its first probe in probes_ (x fastest, then y, then z)
    std::vector<uint8_t> levelNeeded;  // the levels its materials' roughness range reads
  };
  glm::vec3 probeRadiance(size_t probe, const glm::vec3& position, const glm::vec3& dir, float roughness, bool total) const;
  struct Probe {
    int instance = -1;
    glm::vec3 centre{0.0f};
    format::Environment current;    // the last capture, prefiltered, RGBM8
    std::vector<glm::vec3> sum;     // Σ of every capture's prefiltered radiance (float)
    format::Environment total;      // `sum` encoded
    // The distant lights (farLights), the same three; empty while there are none.
    format::Environment currentFar, totalFar;
    std::vector<glm::vec3> sumFar;
  };
  const Scene& scene_;
  MetalEnvironmentOptions options_;
  std::vector<Probe> probes_;
  std::vector<Grid> grids_;
  std::vector<int> gridOf_;                       // per instance
  std::vector<std::vector<uint8_t>> metallic_;    // [instance][primitive]
  glm::vec3 boxLo_{0.0f}, boxHi_{0.0f};           // the static scene's bounds (the projection proxy)
  bool supported_ = true;
  bool hasCurrent_ = false;
};

}  // namespace glim::cook
