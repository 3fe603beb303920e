// What a user asks of a bake, as given (glimcook's options or a program's fields):
// unset values (0, -1, nullopt) mean "the quality preset's value". planBake()
// (bake_plan.h) resolves them against the one preset table and decides each effect;
// option_table.h parses, validates and documents every field from one table.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cooker/capture/radiance_capture.h"
#include "cooker/pack/pack_scene.h"

namespace glim::cook {

enum class BakeQuality : uint8_t { Draft, Default, High };

// The effects a bake can simulate or leave out (docs/bake.md "The plan").
enum class Effect : uint8_t {
  EmissivePass,   // pass 1: what emits (sky, emissive materials, light shapes, point/spot lights)
  DirectLight,    // the analytic lights' light into the bounces (the sun's bounce, point/spot direct)
  Bounces,        // passes after the first
  Metals,         // how metallic surfaces reflect in the bake
  Lightmap,       // atlas, texels, radiosity and encoding for lightmapped instances
  StaticShadow,   // the sun's shadow map and the lightmap's distance field
  Probes,         // the irradiance volume
  Skin,           // skin materials' SKIN records, LUT and curvature attribute
  Environment,    // the sky prefiltered for the backdrop and image-based specular
  DynamicShadow,  // the runtime's dynamic shadow-map permutations
};
constexpr size_t kEffectCount = 10;
const char* effectName(Effect e);                       // "emissive-pass", ...
std::optional<Effect> parseEffect(const std::string& name);

// --unwrap: which static meshes get generated lightmap UVs (docs/bake.md "Unwrap").
//   auto: those without TEXCOORD_1 or whose TEXCOORD_1 overlaps itself, and those with
//   extras.glim.unwrap true, never those with false; always: every one; never: none.
enum class UnwrapMode : uint8_t { Auto, Always, Never };
const char* unwrapModeName(UnwrapMode m);

// auto = the plan decides from the scene; on/off = forced by the user.
enum class EffectMode : uint8_t { Auto, On, Off };

// Who captures the lightmap texels (docs/bake.md "GL raster capture"): rays through Embree, or cube
// maps rendered with GL on a headless context (the cube sampler's texel centres; shadow rays, the
// back-face test, the metals' environments and the probes stay on Embree).
enum class CaptureBackend : uint8_t { Embree, Gl };

struct BakeOptions {
  pack::PackOptions pack;     // pack.target: the (first) target
  std::vector<format::Target> targets;  // --target ios,mac,pc: every target to pack (empty = pack.target)
  BakeQuality quality = BakeQuality::Default;
  int cubeResolution = 0;      // 0 = from quality
  // Lightmap capture (docs/bake.md "Capture"); unset / negative = from quality.
  std::optional<CaptureSampler> sampler;
  CaptureBackend capture = CaptureBackend::Embree;  // --capture embree|gl
  std::optional<CubeFrame> cubeFrame;  // --cube-frame world|normal|twist; unset = twist (the cube sampler only)
  int hemisphereSamples = 0;          // --samples: hemisphere rays per texel; 0 = 3·cube²
  int interpolationPasses = -1;       // --interpolation K: capture every 2^K-th texel first
  float interpolationThreshold = -1.0f;  // --interpolation-threshold; 0 = capture every texel
  // Opt-in, off in every quality preset (docs/bake.md "Adaptive rays", "Interpolation"):
  bool oneSidedInterpolation = false;  // --one-sided-interpolation
  bool linearInterpolation = false;    // --linear-interpolation
  bool adaptiveRays = false;           // --adaptive-rays
  float adaptiveTolerance = -1.0f;     // --adaptive-tolerance T in [0, 1]; negative = 0.01
  int bounces = -1;            // -1 = auto
  double autoEpsilon = 0.0;    // --bounce-epsilon; 0 = from quality
  std::optional<bool> bounceExtrapolation;  // --bounce-extrapolation on|off; unset = from quality
  double laterPassRays = 0.0;  // --later-pass-rays F in (0, 1]; 0 = from quality
  float texelsPerMeter = 0.0f; // --texels-per-meter; 0 = the budget's (docs/bake.md "Density and probes")
  double lightmapBudget = 0.0; // --lightmap-budget: valid texels to aim for; 0 = the scene's density, else the target's budget
  int threads = 0;             // 0 = all cores
  uint32_t seed = 1;           // --seed: the captures' sample patterns (the output depends on it, not on threads)
  int shadowMapResolution = 0; // 0 = from quality
  bool staticShadowRays = false;  // --static-shadow rays: the DF's reference mode (Embree rays to the sun)
  // --instancing on|off: a mesh placed by several static instances is traced as one Embree
  // sub-scene under each instance's transform (docs/bake.md "Instancing"); off copies every
  // instance's triangles into one world-space scene.
  bool instancing = true;
  float probeSpacing = 0.0f;   // --probe-spacing: the default volume's spacing; 0 = from its bounds and the probe budget
  int probeBudget = 0;         // --probe-budget: most probes of the default volume; 0 = 4096
  // Lightmap or probes per instance (docs/bake.md "Lightmap or probes"); unset = 16 and 1.
  UnwrapMode unwrap = UnwrapMode::Auto;  // --unwrap auto|always|never
  double lightmapMinTexels = -1.0;  // --lightmap-min-texels: smaller surfaces (in texels) are probe-lit
  double lightmapMinWidth = -1.0;   // --lightmap-min-width: narrower instances (texels across) are probe-lit
  bool seamStitch = true;      // --seam-stitch on|off: texels on both sides of a chart seam agree (docs/bake.md "Seams")
  std::array<EffectMode, kEffectCount> effects{};  // --effect NAME=on|off
  std::string sky;             // --sky R,G,B | FILE: replaces the scene's sky ("" = the scene's)
  std::string sun;             // --sun AZIMUTH,ELEVATION[,R,G,B]: replaces the scene's sun
  std::string dumpDir;         // "" = no dump
  // Distributed bake (docs/distributed.md): the work directory, shards per step (0 = not
  // given: 1), and whether to continue the bake in the directory. None changes the bytes.
  std::string workDir;         // --work-dir DIR; "" = the single-process bake
  int shards = 0;              // --shards N
  bool resume = false;         // --resume
  // Called with a stage name and its progress in [0, 1]; may be empty.
  std::function<void(const std::string& stage, double fraction)> progress;

  EffectMode effect(Effect e) const { return effects[size_t(e)]; }
};

const char* qualityName(BakeQuality q);

}  // namespace glim::cook
