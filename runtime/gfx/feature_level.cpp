#include "runtime/gfx/feature_level.h"

namespace glim::gfx {

const char* featureLevelName(FeatureLevel level) { return level == FeatureLevel::Gl3 ? "gl3" : "gles2"; }

std::optional<FeatureLevel> parseFeatureLevel(std::string_view name) {
  if (name == "gles2") return FeatureLevel::Gles2;
  if (name == "gl3") return FeatureLevel::Gl3;
  return std::nullopt;
}

platform::Api contextApi(FeatureLevel level) {
  return level == FeatureLevel::Gl3 ? platform::Api::GL3 : platform::Api::GLES2;
}

int fragmentSamplerBudget(FeatureLevel level) { return platform::fragmentSamplerBudget(contextApi(level)); }

Result<FeatureLevel> chooseFeatureLevel(const ProfileLevels* profile, std::optional<FeatureLevel> request) {
  if (request) {
    if (*request == FeatureLevel::Gl3 && profile && !profile->gl3)
      return makeError("device profile " + profile->name + " has no GL3 feature level (" + profile->description +
                       "); use --api gles2");
    return *request;
  }
  if (profile && !profile->gl3) return FeatureLevel::Gles2;
  return FeatureLevel::Gl3;
}

Result<FeatureLevelChoice> resolveFeatureLevel(const platform::DeviceCaps& caps, const ProfileLevels* profile,
                                               std::optional<FeatureLevel> request) {
  const FeatureLevel contextLevel = caps.api == platform::Api::GL3 ? FeatureLevel::Gl3 : FeatureLevel::Gles2;
  FeatureLevelChoice choice;
  choice.level = contextLevel;
  if (request && *request != contextLevel)
    return makeError(std::string("feature level ") + featureLevelName(*request) + " requested on a " +
                     platform::apiName(caps.api) + " context");
  if (contextLevel == FeatureLevel::Gl3) {
    if (profile && !profile->gl3)
      return makeError("device profile " + profile->name + " cannot run GL3; make a GLES2 context");
    if (caps.majorVersion < 3 || (caps.majorVersion == 3 && caps.minorVersion < 3))
      return makeError("GL3 feature level needs OpenGL 3.3 core; the context is " + caps.version);
    choice.reason = request ? "GL3 requested" : "GL3: the context is desktop GL " + std::to_string(caps.majorVersion) +
                                                    "." + std::to_string(caps.minorVersion) + " core";
  } else {
    if (caps.maxFragmentTextureUnits < platform::kGles2FragmentSamplerBudget)
      return makeError("GLES2 feature level needs " + std::to_string(platform::kGles2FragmentSamplerBudget) +
                       " fragment texture units; the device has " +
                       std::to_string(caps.maxFragmentTextureUnits));
    if (request)
      choice.reason = "GLES2 requested";
    else if (profile && !profile->gl3)
      choice.reason = "GLES2: device profile " + profile->name + " is OpenGL ES 2.0 class";
    else
      choice.reason = "GLES2: the context is an ES 2.0 context";
    choice.reason += " (ESSL 1.00, " + std::to_string(platform::kGles2FragmentSamplerBudget) +
                     " fragment samplers, ES 2.0 API + queried extensions)";
  }
  return choice;
}

}  // namespace glim::gfx
