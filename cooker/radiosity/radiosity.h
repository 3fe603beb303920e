// Radiosity by cube-map capture (docs/bake.md "Passes"):
//   pass 1 sees only emissive things — sky, emissive materials, sphere/box lights —
//          plus the static point/spot lights' direct term (analytic);
//   pass 2 sees surfaces lit by the analytic lights (with visibility) and by pass 1;
//   pass k ≥ 3 sees surfaces lit by pass k−1.
// Each pass captures every valid lightmap texel (and every vertex of static meshes
// without lightmap UVs, which are lit per vertex during the bake so that they bounce
// light instead of showing black or glowing) and adds the result to the accumulated
// incoming radiance. Hit points shade as Lo = Le + albedo/π · E; with RadiosityOptions::metals,
// metallic ones add their specular reflection of the previous pass (metal_environment.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "cooker/texels/texels.h"
#include "runtime/math/sh.h"

namespace glim::cook {

struct RadiosityOptions {
  int cubeResolution = 32;
  int bounces = -1;            // passes after the first; -1 = auto
  double autoEpsilon = 1e-3;   // auto: stop when a pass adds less than this share of the accumulated energy
  int maxPasses = 100;         // auto's ceiling
  // Convergence of the bounces (docs/bake.md "Convergence of the bounces"); off and 1 = the
  // plain series, bit for bit.
  // Tail extrapolation: per instance and colour channel, once the ratio r of successive
  // passes' energies has settled, every point gets its geometric tail r/(1−r) × its last
  // increments (bounce_convergence.h); auto then stops when the tails' error bounds plus what
  // the series without a tail would still add at their last ratio are below autoEpsilon of
  // the total.
  bool bounceExtrapolation = false;
  // With the tail: a series whose ratio still rises toward the scene's settled ones, or wanders
  // in their noise, gets its tail under their ceiling (estimateSceneTails); false = only the
  // settled series get one (the rule before; benchmarks keep it as a row).
  bool tailCeiling = true;
  // Passes that see only reflected light (pass 2 without a sun, pass ≥ 3) trace this share of
  // the first pass's rays × their predicted energy relative to the brightest direct pass, at
  // least 1/16 of them; 1 = every pass as the first.
  double laterPassRays = 1.0;
  bool jitter = false;
  CaptureSampler sampler = CaptureSampler::Cube;
  int hemisphereSamples = 0;   // CaptureSampler::Hemisphere: rays per texel; 0 = 3·cubeResolution²
  CubeFrame cubeFrame = CubeFrame::World;  // Cube sampler: how each texel's cube is turned (cube_sh.h)
  // Adaptive interpolation (as lightmapper.h): with k passes, each pass captures every 2^k-th
  // texel of a page, then, level by level down to 1, interpolates a texel from its captured
  // neighbours 2^j away when they all belong to the same chart (same instance, consistent
  // positions and normals, no invalid texel) and agree within `interpolationThreshold`
  // (relative to their L0 luma), and captures it otherwise. 0 passes, or threshold 0, =
  // every texel captured (bit-identical to no interpolation).
  int interpolationPasses = 0;
  float interpolationThreshold = 0.0f;
  // One-sided interpolation (docs/bake.md "Interpolation"): where a texel's full set of
  // neighbours is not there (chart edge, hole, fold), try the pairs that are — a centre texel
  // takes either diagonal of its 4 corners; an edge texel, after the level's centres are
  // done, the two centres along the other axis — each pair under the same chart checks and
  // agreement test. Off = the full sets only (bit-identical to before).
  bool oneSidedInterpolation = false;
  // Linear interpolation test (docs/bake.md "Adaptive interpolation"): where a pair's two
  // outer neighbours 3 steps out are in the chart, accept the pair when the 4 values lie on a
  // line (every least-squares residual below threshold/2 of L0) instead of when they are
  // within the threshold of each other: gradients interpolate, steps and curvature do not.
  bool linearInterpolationTest = false;
  // Adaptive ray count per texel (CaptureOptions::adaptiveRays; Hemisphere sampler only).
  bool adaptiveRays = false;
  float adaptiveTolerance = 0.01f;
  // The bake plan's decisions (cooker/plan): pass 1's emitters (sky, emissive surfaces, light
  // shapes; forced = captured even with none), the analytic lights, and the passes after pass 1.
  bool emissivePass = true;
  bool forceEmissivePass = false;
  bool directLight = true;
  bool bouncesOn = true;
  // Effect::Metals: metallic surfaces (metallicFactor > 0.5) reflect specularly — each pass
  // captures a prefiltered environment at every metallic instance's centre and the next pass's
  // rays that hit the metal see its reflection of it (cooker/radiosity/metal_environment.h,
  // docs/bake.md "Metals"). Off: the interim, metals are Lambertian with their base colour
  // (bit for bit the bake before metals were reflected).
  bool metals = false;
  // Texels per side of each metal environment's prefiltered levels (captured at twice that):
  // the reflection's angular resolution (docs/bake.md "Metals").
  int metalEnvironmentSize = 64;
  // Metres between a metallic instance's captures along each axis (at most 4 per axis; ≤ 0: one
  // capture, at the centre of its bounds).
  float metalProbeSpacing = 1.0f;
  uint32_t seed = 1;
  int threads = 0;
  float normalOffset = 0.0f;   // 0 = from the scene size (1e-5 of the diagonal, at least 1e-4 m)
  int dilationPasses = 4;
  // Keep every pass's irradiance (LightmapLighting::passIrradiance: a page-sized buffer per
  // pass, 12 bytes a texel each, for --dump); off leaves it empty.
  bool keepPassIrradiance = true;
  // Progress of the pass in flight: (pass, points done, points in all); may be empty.
  std::function<void(int, size_t, size_t)> progress;
  // Called as each pass begins, before its captures: the pass, every bake point's outgoing
  // radiance that its captures see at hits, and whether they see the emitters (sky, shape
  // lights). Everything a pass's captures depend on beyond the scene and their own points and
  // options; cooker/distribute keys the pass's work files by it. May be empty.
  std::function<void(int pass, const std::vector<glm::vec3>& lo, bool seesEmitters)> passStarts;
};

struct PassReport {
  int pass = 0;
  double seconds = 0.0;
  uint64_t rays = 0;
  size_t captured = 0;        // bake points captured in this pass
  size_t interpolated = 0;    // lightmap texels interpolated from captured neighbours
  size_t refinedAtEdges = 0;  // of the captured: between coarse texels, but at a chart edge or hole
  size_t refinedByValue = 0;  // of the captured: between coarse texels whose values disagree
  size_t earlyStops = 0;      // adaptiveRays: captured points that stopped after the first batch
  double energy = 0.0;        // sum over valid texels of the pass's irradiance luma
  double relativeGain = 0.0;  // energy / accumulated energy after the pass
};

// The geometric tail of the bounces (RadiosityOptions::bounceExtrapolation).
struct BounceTail {
  size_t series = 0;        // (instance, colour channel) series that carried light in the last bounce
  size_t extrapolated = 0;  // of those, the ones given a tail
  size_t underCeiling = 0;  // of those, the ones whose rising ratio the settled ones bound (estimateTail)
  const char* firstRefusal = "";  // why the first series without a tail has none
  // Luma of per-point irradiance sums over every bake point (texels and vertices):
  double total = 0.0;       // passes + tail
  double tail = 0.0;        // the tail
  double bound = 0.0;       // the tail's error bound
  double remaining = 0.0;   // bound + what the series without a tail would add at their last ratio (∞ if ≥ 1)
};

struct FinalLighting;  // opaque: every bake point's final outgoing radiance, for later captures

struct LightmapLighting {
  int pageSize = 0;
  std::vector<std::vector<math::Sh1Rgb>> sh;  // [page][texel] accumulated incoming radiance, dilated
  std::vector<std::vector<uint8_t>> valid;    // [page][texel] 1 where sh holds data (after dilation)
  // [page][texel] 1 where the first pass captured the texel, 0 where it interpolated it (or the
  // texel is not valid); interpolation decides afresh in every pass.
  std::vector<std::vector<uint8_t>> captured;
  // [pass][page][texel]: irradiance along the texel normal from that pass alone (for --dump and
  // tests); empty pages when RadiosityOptions::keepPassIrradiance is off.
  std::vector<std::vector<std::vector<glm::vec3>>> passIrradiance;
  std::vector<PassReport> passes;
  BounceTail tail;                 // bounceExtrapolation only
  std::vector<std::string> notes;  // what was skipped and why
  uint64_t rays = 0;
  uint64_t lightSamples = 0;       // (point, analytic light) pairs sampled, each with a shadow ray
  std::shared_ptr<const FinalLighting> final;
};

float defaultNormalOffset(const Scene& scene);

LightmapLighting bakeLightmap(const Scene& scene, const AtlasLayout& atlas, const TexelSet& texels,
                              const RadianceCapture& capture, const RadiosityOptions& options);

// What a capture sees once the bake is done (the irradiance volume's probes): the sky and
// emitters, and every static surface's final outgoing radiance, Le + albedo/π ·
// (accumulated incoming light + the sun's direct light). `scene`, `atlas` and `lighting`
// must outlive the returned function.
RadianceFn finalRadiance(const Scene& scene, const AtlasLayout& atlas, const LightmapLighting& lighting);

// Irradiance along a texel's normal of the accumulated lighting, for every texel ([page][texel]).
std::vector<std::vector<glm::vec3>> accumulatedIrradiance(const LightmapLighting& lighting, const TexelSet& texels);

}  // namespace glim::cook
