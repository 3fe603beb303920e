// The runtime's feature level: which shader dialect and which slice of the GL
// API glim's renderer uses on a context, resolved once, in one function.
//   GLES2: ESSL 1.00 (shaders_gles2/), the ES 2.0 API plus queried extensions
//          only — even where the driver offers ES 3.2 — and at most 8 fragment
//          samplers, no vertex textures.
//   GL3:   GLSL 330 core (shaders_gl3/), the GL 3.3 core API, 16 samplers.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "platform/device_caps.h"
#include "platform/result.h"

namespace glim::gfx {

enum class FeatureLevel { Gles2, Gl3 };

const char* featureLevelName(FeatureLevel level);  // "gles2", "gl3"
std::optional<FeatureLevel> parseFeatureLevel(std::string_view name);
platform::Api contextApi(FeatureLevel level);

// Fragment sampler budget of the feature level (platform::fragmentSamplerBudget:
// GLES2 8, GL3 16).
int fragmentSamplerBudget(FeatureLevel level);

// What a device profile says about the feature levels (runtime/quality's
// DeviceProfile gives it, render::setupView passes it on; gfx does not read
// profiles itself). Null where there is no profile.
struct ProfileLevels {
  std::string name;         // for messages
  std::string description;
  bool gl3 = true;          // the device can run the GL3 feature level
};

// Which context to make, before there is one: the user's request if any, else
// GL3 where the profile (or, without a profile, the desktop) can run it, GLES2
// otherwise. Fails when the request exceeds the profile ("--api gl3" with a
// GLES2-only device profile).
Result<FeatureLevel> chooseFeatureLevel(const ProfileLevels* profile, std::optional<FeatureLevel> request);

struct FeatureLevelChoice {
  FeatureLevel level = FeatureLevel::Gles2;
  std::string reason;
};

// The one place the feature level is resolved, once a context exists: caps of
// that context (already clamped to the profile), the profile (may be null) and
// the user's override (may be empty). Fails, with the reason, when the context
// cannot run the requested level.
Result<FeatureLevelChoice> resolveFeatureLevel(const platform::DeviceCaps& caps, const ProfileLevels* profile,
                                               std::optional<FeatureLevel> request);

}  // namespace glim::gfx
