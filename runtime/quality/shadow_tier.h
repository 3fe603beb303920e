// Shadow tiers: which dynamic shadow the renderer draws on this device, how its
// map is stored and with which ESM exponent. One function decides from the
// (profile-clamped) DeviceCaps, an optional device profile and the user's
// request; docs/tiers.md lists the rules in the order they apply.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "platform/context.h"
#include "platform/device_caps.h"

namespace glim::quality {

struct DeviceProfile;

// Highest first: a tier that cannot run falls back to the next one down.
enum class ShadowTier { StaticEsm, StaticHard, StaticOnly };
enum class TierRequest { Auto, Esm, Hard, Static };  // --tier auto|esm|hard|static

// How the dynamic shadow map is stored. ESM stores a log-space-filtered depth d~ in [0,1]
// (d~ = (1/c) ln sum w_i exp(c z_i)), visibility = exp(min(0, c (d~ - z_receiver))), so no storage
// can overflow; the storages differ in precision and filtering:
enum class ShadowStorage {
  None,              // StaticOnly
  EsmFloat32,        // RGBA32F/R32F colour target, needs float render + linear filtering of float
  EsmHalf16,         // half-float colour target, needs half-float render + half-float linear filtering
  EsmRgba8,          // d~ packed into RGBA8 (no hardware filtering; shader taps), needs fragment highp
  HardDepthTexture,  // depth texture, compare in shader (needs OES_depth_texture on ES; core on GL3)
  HardRgba8,         // depth packed in RGBA8 colour (works everywhere; the fallback)
};

struct TierChoice {
  ShadowTier tier = ShadowTier::StaticOnly;
  ShadowStorage storage = ShadowStorage::None;
  // c for the ESM storages (0 otherwise): the largest exponent that keeps the visibility error
  // from the storage's and the fragment shader's precision within kEsmVisibilityErrorBound
  // (esm_precision.h, docs/tiers.md).
  float esmExponent = 0.0f;
  int shadowMapSize = 0;      // texels per side (0 for StaticOnly)
  std::vector<std::string> reasons;  // one sentence per rule that decided, in order, human readable

  // Added for the renderer and for logs:
  platform::Api featureLevel = platform::Api::GLES2;  // the level whose sampler budget applied
  int samplerBudget = 0;      // fragment samplers the feature level allows on this device
  int samplersNeeded = 0;     // fragmentSamplersNeeded(tier)
};

const char* tierName(ShadowTier);        // "static+esm", "static+hard", "static"
const char* storageName(ShadowStorage);  // "none", "esm-float32", "esm-half16", "esm-rgba8",
                                         // "hard-depth-texture", "hard-rgba8"
const char* requestName(TierRequest);    // "auto", "esm", "hard", "static"
std::optional<TierRequest> parseTierRequest(std::string_view);  // "auto","esm","hard","static"
std::optional<ShadowTier> parseTierName(std::string_view);      // the tierName() strings

// Sampler budget of a feature level (defined once, in platform/device_caps.h).
constexpr int kGles2SamplerBudget = platform::kGles2FragmentSamplerBudget;
constexpr int kGl3SamplerBudget = platform::kGl3FragmentSamplerBudget;

// The feature level whose budget applies: GL3 when the context is GL3 and the profile (if any)
// has a GL3 level, GLES2 otherwise.
platform::Api tierFeatureLevel(const platform::DeviceCaps& caps, const DeviceProfile* profile);
// min(feature level budget, caps.maxFragmentTextureUnits).
int samplerBudget(const platform::DeviceCaps& caps, const DeviceProfile* profile);

// The storage the tier would use on these caps, or nullopt (with *whyNot filled, one clause)
// when the tier cannot run there (samplers are not checked here). StaticOnly gives None.
std::optional<ShadowStorage> storageForTier(ShadowTier tier, const platform::DeviceCaps& caps,
                                            std::string* whyNot = nullptr);

// caps are the (already clamped, see clampCaps) capabilities of the context the renderer runs on;
// profile may be null (unknown device → capability-based rule). fragmentSamplersNeeded(tier) is
// part of the decision: a tier needs its samplers within the feature level's budget.
// Never fails: a request the device cannot run falls back to the next lower tier, with the
// reason in `reasons`.
TierChoice selectShadowTier(const platform::DeviceCaps& caps, const DeviceProfile* profile,
                            TierRequest request);

}  // namespace glim::quality
