// The bake plan: the one place where quality presets are resolved, options are
// validated and each effect is decided with a reason (docs/bake.md "The plan").
// The bake (cooker/bake) and the packer only carry it out; the level's META
// stores it (key "plan") and `glimcook verify` prints it; `glimcook plan` prints
// it before anything is baked, with a cost estimate (cooker/bake/estimate.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"
#include "platform/result.h"

namespace glim::cook {

// One row of the preset table (docs/bake.md "Quality presets").
struct QualityPreset {
  BakeQuality quality;
  int cubeResolution;          // probes' cube and the hemisphere's rows (3N² rays per texel)
  CaptureSampler sampler;
  int interpolationPasses;
  float interpolationThreshold;
  double autoEpsilon;          // --bounces auto: stop when a pass adds less than this share
  bool bounceExtrapolation;    // the bounces' geometric tail (docs/bake.md "Convergence of the bounces")
  double laterPassRays;        // share of pass 1's rays for reflected-light passes; 1 = equal rays
  bool jitter;                 // cube sampler and probes: jittered cube texels
  int shadowMapResolution;     // the sun's whole-level shadow map
};
const QualityPreset& qualityPreset(BakeQuality q);

// Every bake setting with the presets applied: what the stages run with.
struct BakeSettings {
  BakeQuality quality = BakeQuality::Default;
  int cubeResolution = 32;
  CaptureSampler sampler = CaptureSampler::Hemisphere;
  CaptureBackend capture = CaptureBackend::Embree;  // gl: the cube sampler without jitter
  CubeFrame cubeFrame = CubeFrame::World;  // the cube sampler's cubes (cube_sh.h); World with the hemisphere
  int hemisphereSamples = 0;   // 0 = 3·cubeResolution²
  int raysPerPoint = 0;        // what one lightmap capture traces at most (hemisphere: 3R²; cube: 3N²)
  int interpolationPasses = 0;
  float interpolationThreshold = 0.0f;
  bool oneSidedInterpolation = false;
  bool linearInterpolation = false;
  bool adaptiveRays = false;
  float adaptiveTolerance = 0.01f;
  int bounces = -1;            // -1 = auto
  double autoEpsilon = 1e-3;
  bool bounceExtrapolation = false;
  double laterPassRays = 1.0;
  int maxPasses = 100;
  bool jitter = false;
  float texelsPerMeter = 4.0f;  // the lightmap density (docs/bake.md "Density and probes")
  std::string densitySource;    // where it came from, in words ("--lightmap-budget 65536", ...)
  double lightmapBudget = 0.0;  // the valid texels the density was searched for; 0 = given
  int shadowMapResolution = 8192;
  bool staticShadowRays = false;
  float probeSpacing = 0.0f;        // the default volume's; 0 = from its bounds and probeBudget
  bool probeSpacingForced = false;  // --probe-spacing given: it also replaces the scene's volumes' spacing
  int probeBudget = 4096;           // most probes of the default volume (--probe-budget)
  uint32_t seed = 1;
  UnwrapMode unwrap = UnwrapMode::Auto;
  double lightmapMinTexels = 16.0;
  double lightmapMinWidth = 1.0;
  bool seamStitch = true;
  int threads = 0;
};

struct EffectDecision {
  Effect effect = Effect::EmissivePass;
  bool on = false;
  bool forced = false;    // the user's --effect decided, not the scene
  std::string reason;     // one sentence: what in the scene calls for it, or why it is left out
};

// Lightmap or probes, per scene instance.
struct InstancePlan {
  std::string name;
  bool lightmapped = false;
  std::string reason;
};

// The seam stitch, a step of the lightmap between the radiosity and the encode (docs/bake.md
// "Seams"), decided from the lightmapped meshes' UV seams (cooker/seams/seam_edges.h).
struct SeamPlan {
  bool on = false;
  bool forced = false;      // --seam-stitch off
  size_t edges = 0;         // smooth seam edges over the lightmapped instances
  size_t instances = 0;     // lightmapped instances with at least one
  size_t creases = 0;       // seams across hard edges, left alone
  std::string reason;
};

struct BakePlan {
  BakeSettings settings;
  std::array<EffectDecision, kEffectCount> effects;
  SeamPlan seams;
  std::vector<InstancePlan> instances;  // one per Scene::instances entry
  // Scene facts the decisions used.
  float meanAlbedo = 0.0f;      // area-weighted luma of the lightmapped surfaces' base colour
  size_t emissiveMaterials = 0, metallicMaterials = 0, skinMaterials = 0;
  size_t dynamicInstances = 0, lightmappedInstances = 0, probeLitInstances = 0;
  std::string sky, sun;         // where the sky / sun came from when not the file ("--sky ...", the default sky)

  const EffectDecision& operator[](Effect e) const { return effects[size_t(e)]; }
  EffectDecision& operator[](Effect e) { return effects[size_t(e)]; }
  bool on(Effect e) const { return effects[size_t(e)].on; }

  // The decisions and settings as JSON: same plan -> same bytes (no times, no paths).
  std::string json(int indent = 2) const;
  // One line per effect, "name: on|off (forced): reason", and the seam stitch's when lightmapped.
  std::vector<std::string> lines() const;
};

// Validates `options` (option_table.h's ranges; an error names the option and the
// allowed range) and decides every effect for `scene`. A forced effect the scene cannot
// have (a static shadow without a directional light) is an error naming the effect.
Result<BakePlan> planBake(const Scene& scene, const BakeOptions& options);

// The resolved settings alone (no scene): what `--help` prints as each preset's defaults.
BakeSettings resolveSettings(const BakeOptions& options, const Scene* scene = nullptr);

}  // namespace glim::cook
