// selectShadowTier: request -> starting tier -> capability checks down the
// tiers -> storage, exponent and map size. Every rule that decides adds one
// sentence to TierChoice::reasons.
#include "runtime/quality/shadow_tier.h"

#include <algorithm>
#include <cstdio>

#include "runtime/quality/device_profile.h"
#include "runtime/quality/esm_precision.h"

namespace glim::quality {
namespace {

std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

std::optional<ShadowTier> lowerTier(ShadowTier tier) {
  switch (tier) {
    case ShadowTier::StaticEsm: return ShadowTier::StaticHard;
    case ShadowTier::StaticHard: return ShadowTier::StaticOnly;
    case ShadowTier::StaticOnly: return std::nullopt;
  }
  return std::nullopt;
}

const char* levelName(platform::Api api) { return api == platform::Api::GL3 ? "GL3" : "GLES2"; }

bool filterableFloat32(const platform::DeviceCaps& c) {
  return c.ext.OES_texture_float && c.ext.OES_texture_float_linear && c.renderableFloat;
}
bool filterableHalf16(const platform::DeviceCaps& c) {
  return c.ext.OES_texture_half_float && c.ext.OES_texture_half_float_linear && c.renderableHalfFloat;
}
bool depthTextures(const platform::DeviceCaps& c) { return c.ext.OES_depth_texture && c.renderableDepthTexture; }

std::string yesNo(bool b) { return b ? "yes" : "no"; }

std::string storageSentence(ShadowStorage storage, const platform::DeviceCaps& c) {
  const std::string f32 = "float32 (texture " + yesNo(c.ext.OES_texture_float) + ", linear " +
                          yesNo(c.ext.OES_texture_float_linear) + ", renderable " + yesNo(c.renderableFloat) + ")";
  const std::string f16 = "half-float (texture " + yesNo(c.ext.OES_texture_half_float) + ", linear " +
                          yesNo(c.ext.OES_texture_half_float_linear) + ", renderable " +
                          yesNo(c.renderableHalfFloat) + ")";
  switch (storage) {
    case ShadowStorage::EsmFloat32:
      return "Storage esm-float32: the device renders to and linearly filters 32-bit float textures.";
    case ShadowStorage::EsmHalf16:
      return "Storage esm-half16: no filterable renderable " + f32 +
             " target, but the device renders to and linearly filters half-float textures.";
    case ShadowStorage::EsmRgba8:
      return "Storage esm-rgba8: no filterable renderable " + f32 + " or " + f16 +
             " target; d~ is packed into 24 bits of RGBA8 and filtered by shader taps in highp.";
    case ShadowStorage::HardDepthTexture:
      return std::string("Storage hard-depth-texture: depth textures are renderable (") +
             (c.es ? "OES_depth_texture" : c.api == platform::Api::GL3 ? "core in GL3" : "desktop depth textures") +
             ").";
    case ShadowStorage::HardRgba8:
      return "Storage hard-rgba8: no renderable depth texture (OES_depth_texture " +
             yesNo(c.ext.OES_depth_texture) + ", renderable " + yesNo(c.renderableDepthTexture) +
             "); depth is packed into RGBA8 colour.";
    case ShadowStorage::None: break;
  }
  return "Storage none: static shadow only, no dynamic shadow map.";
}

char* formatNumber(char* buf, std::size_t size, double v) {
  std::snprintf(buf, size, "%.2g", v);
  return buf;
}

}  // namespace

const char* tierName(ShadowTier tier) {
  switch (tier) {
    case ShadowTier::StaticEsm: return "static+esm";
    case ShadowTier::StaticHard: return "static+hard";
    case ShadowTier::StaticOnly: return "static";
  }
  return "static";
}

const char* storageName(ShadowStorage storage) {
  switch (storage) {
    case ShadowStorage::None: return "none";
    case ShadowStorage::EsmFloat32: return "esm-float32";
    case ShadowStorage::EsmHalf16: return "esm-half16";
    case ShadowStorage::EsmRgba8: return "esm-rgba8";
    case ShadowStorage::HardDepthTexture: return "hard-depth-texture";
    case ShadowStorage::HardRgba8: return "hard-rgba8";
  }
  return "none";
}

const char* requestName(TierRequest request) {
  switch (request) {
    case TierRequest::Auto: return "auto";
    case TierRequest::Esm: return "esm";
    case TierRequest::Hard: return "hard";
    case TierRequest::Static: return "static";
  }
  return "auto";
}

std::optional<TierRequest> parseTierRequest(std::string_view s) {
  for (TierRequest r : {TierRequest::Auto, TierRequest::Esm, TierRequest::Hard, TierRequest::Static})
    if (s == requestName(r)) return r;
  return std::nullopt;
}

std::optional<ShadowTier> parseTierName(std::string_view s) {
  for (ShadowTier t : {ShadowTier::StaticEsm, ShadowTier::StaticHard, ShadowTier::StaticOnly})
    if (s == tierName(t)) return t;
  return std::nullopt;
}

platform::Api tierFeatureLevel(const platform::DeviceCaps& caps, const DeviceProfile* profile) {
  if (caps.api == platform::Api::GL3 && (profile == nullptr || profile->gl3)) return platform::Api::GL3;
  return platform::Api::GLES2;
}

int samplerBudget(const platform::DeviceCaps& caps, const DeviceProfile* profile) {
  const int level = platform::fragmentSamplerBudget(tierFeatureLevel(caps, profile));
  return std::max(0, std::min(level, caps.maxFragmentTextureUnits));
}

std::optional<ShadowStorage> storageForTier(ShadowTier tier, const platform::DeviceCaps& caps,
                                            std::string* whyNot) {
  switch (tier) {
    case ShadowTier::StaticOnly: return ShadowStorage::None;
    case ShadowTier::StaticHard:
      return depthTextures(caps) ? ShadowStorage::HardDepthTexture : ShadowStorage::HardRgba8;
    case ShadowTier::StaticEsm:
      if (filterableFloat32(caps)) return ShadowStorage::EsmFloat32;
      if (filterableHalf16(caps)) return ShadowStorage::EsmHalf16;
      if (caps.fragmentHighpFloat) return ShadowStorage::EsmRgba8;
      if (whyNot)
        *whyNot =
            "no ESM storage: no renderable, linearly filtered float32 or half-float target, and no "
            "fragment highp to unpack a 24-bit RGBA8 depth";
      return std::nullopt;
  }
  return std::nullopt;
}

TierChoice selectShadowTier(const platform::DeviceCaps& caps, const DeviceProfile* profile,
                            TierRequest request) {
  TierChoice choice;
  std::vector<std::string>& reasons = choice.reasons;
  choice.featureLevel = tierFeatureLevel(caps, profile);
  choice.samplerBudget = samplerBudget(caps, profile);
  const std::string profileName = profile ? quoted(profile->name) : std::string();

  // Rule 1: the request gives the starting tier.
  ShadowTier start = ShadowTier::StaticEsm;
  switch (request) {
    case TierRequest::Static:
      start = ShadowTier::StaticOnly;
      reasons.push_back("Request 'static': static shadow only, whatever the device can do.");
      break;
    case TierRequest::Esm:
    case TierRequest::Hard:
      start = request == TierRequest::Esm ? ShadowTier::StaticEsm : ShadowTier::StaticHard;
      reasons.push_back(std::string("Request ") + quoted(requestName(request)) + ": " + tierName(start) +
                        " is forced, over any profile preference, where the device can run it.");
      break;
    case TierRequest::Auto:
      if (profile && profile->preferredTier) {
        start = *profile->preferredTier;
        reasons.push_back("Auto: profile " + profileName + " prefers " + tierName(start) + " (" +
                          profile->reason + ").");
      } else if (profile) {
        reasons.push_back("Auto: profile " + profileName +
                          " states no preferred tier, so the capability rule applies: the best tier the "
                          "device can run.");
      } else {
        reasons.push_back(
            "Auto without a device profile: capability rule, the best tier the device can run.");
      }
      break;
  }

  // Rule 2: the feature level sets the sampler budget.
  if (caps.api == platform::Api::GL3 && choice.featureLevel == platform::Api::GLES2) {
    reasons.push_back("Profile " + profileName +
                      " has no GL3 feature level, so the GLES2 budget of " + std::to_string(kGles2SamplerBudget) +
                      " fragment samplers applies on this GL3 context.");
  }

  // Rule 3: walk down until a tier fits the budget and has a storage.
  ShadowTier tier = start;
  std::optional<ShadowStorage> storage;
  for (;;) {
    std::string why;
    const int needed = fragmentSamplersNeeded(tier);
    if (needed > choice.samplerBudget) {
      why = "it needs " + std::to_string(needed) + " fragment samplers and the " +
            levelName(choice.featureLevel) + " feature level gives " + std::to_string(choice.samplerBudget) +
            " on this device";
    } else {
      storage = storageForTier(tier, caps, &why);
    }
    if (storage) break;
    const std::optional<ShadowTier> lower = lowerTier(tier);
    if (!lower) {
      // StaticOnly is the floor: never fail, but say the budget is short.
      reasons.push_back(std::string("static is the lowest tier and runs anyway, but ") + why +
                        "; the renderer must leave optional material textures out.");
      storage = ShadowStorage::None;
      break;
    }
    reasons.push_back(std::string(tierName(tier)) + " is not possible: " + why + "; falling back to " +
                      tierName(*lower) + ".");
    tier = *lower;
  }
  choice.tier = tier;
  choice.storage = *storage;
  choice.samplersNeeded = fragmentSamplersNeeded(tier);

  if (tier == ShadowTier::StaticOnly) {
    if (request != TierRequest::Static)  // the request's own sentence already says it
      reasons.push_back("Tier static: no dynamic shadow map (" + std::to_string(choice.samplersNeeded) +
                        " fragment samplers).");
    return choice;
  }

  // Rule 4: storage (the best the tier's list allows).
  reasons.push_back(storageSentence(choice.storage, caps));

  // Rule 5: ESM exponent from the storage and shader precision.
  if (tier == ShadowTier::StaticEsm) {
    choice.esmExponent = esmExponent(choice.storage, caps);
    char a[32], b[32];
    reasons.push_back("ESM exponent c = " + std::to_string(int(choice.esmExponent)) + ": storage error " +
                      formatNumber(a, sizeof a, esmStorageDepthError(choice.storage)) + " + fragment " +
                      (caps.fragmentHighpFloat ? "highp" : "mediump") + " (" +
                      std::to_string(esmShaderFloatBits(caps)) + " bits) error " +
                      formatNumber(b, sizeof b, esmShaderDepthError(choice.storage, caps)) +
                      " keep the visibility error within 1/64" +
                      (choice.esmExponent >= kEsmMaxExponent ? " (capped at 80)" : "") + ".");
  }

  // Rule 6: map size, from the profile or the default, within the device's limits.
  int size = profile ? profile->shadowMapSize : 1024;
  int limit = size;
  for (int l : {caps.maxTextureSize, caps.maxRenderbufferSize, caps.maxViewportWidth, caps.maxViewportHeight})
    if (l > 0) limit = std::min(limit, l);
  int pow2 = 1;
  while (pow2 * 2 <= limit) pow2 *= 2;
  const bool clamped = pow2 < size;
  choice.shadowMapSize = pow2;
  reasons.push_back("Shadow map " + std::to_string(pow2) + " texels per side: " +
                    (profile ? "profile " + profileName : std::string("the default without a profile")) +
                    (clamped ? ", lowered from " + std::to_string(size) + " to fit the device's texture, "
                                   "renderbuffer and viewport limits."
                             : "."));
  return choice;
}

}  // namespace glim::quality
