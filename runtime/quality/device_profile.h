// Device profiles: what a class of devices can do and which shadow tier it
// should run, read from runtime/quality/device_profiles.txt (embedded into the
// library at build time; the text file is the source of truth). clampCaps
// lowers the caps of the context glim really runs on to a profile, so every
// tier and fallback path can be exercised on a desktop driver (llvmpipe).
// The file format and every field are described in docs/tiers.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "platform/device_caps.h"
#include "platform/result.h"
#include "runtime/quality/shadow_tier.h"

namespace glim::quality {

struct DeviceProfile {
  std::string name;         // "ios-sgx543", "ios-a7", ... lowercase, [a-z0-9-]
  std::string description;  // "iPhone 4S / iPad 2 class: PowerVR SGX543MP2, OpenGL ES 2.0 only"
  std::string platform;     // "ios" | "mac" | "pc" (any [a-z0-9-] word is accepted)
  bool gl3 = false;         // the device can run glim's GL3 feature level (GLES3-class or desktop GL 3.3)
  // Limits applied by clampCaps (min of ints, AND of booleans):
  int maxFragmentTextureUnits = 8, maxTextureSize = 2048, maxVertexTextureUnits = 0;
  int fragmentMediumpFloatBits = 10;  // mantissa bits of mediump float (ES minimum 10; desktop 23)
  bool depthTexture = false, depth24 = false, halfFloatTexture = false, halfFloatLinear = false,
       halfFloatRenderable = false, floatTexture = false, floatLinear = false,
       floatRenderable = false, fragmentHighp = false, standardDerivatives = false,
       shadowSamplers = false, textureLod = false;
  // Full non-power-of-two textures (mips, repeat). Optional in the file: without the
  // key it is the value of gl3 (core in ES 3.0 and GL 3.3; ES 2.0 needs OES_texture_npot).
  bool textureNpot = false;
  std::optional<ShadowTier> preferredTier;  // the tier Auto picks when capability allows
  int shadowMapSize = 1024;
  std::string reason;       // why this profile prefers that tier (fill rate, bandwidth, ...)
  int line = 0;             // line of the profile's [name] header in its source (for messages)
};

const std::vector<DeviceProfile>& builtinProfiles();        // parsed once from the embedded data file
const DeviceProfile* findProfile(std::string_view name);     // nullptr if unknown
std::string_view builtinProfilesText();                      // the embedded data file, verbatim

// Parse a profile file (so users can ship their own); errors name `sourceName`, the line and the key:
// "my_profiles.txt:12: profile 'ios-sgx543': key 'gl3': bad value 'yes' (expected true or false)".
glim::Result<std::vector<DeviceProfile>> parseDeviceProfiles(std::string_view text,
                                                             std::string_view sourceName);

// The real caps clamped to the profile, so every tier and fallback path can run on llvmpipe: ints take
// the min, extension booleans (caps.ext.*), renderable*, textureNpot and fragmentHighp are ANDed with the
// profile's. Extension names the profile takes away are also removed from caps.extensions, so
// hasExtension() agrees. caps.api, the version and the strings are left as they are.
platform::DeviceCaps clampCaps(const platform::DeviceCaps& caps, const DeviceProfile& profile);

// Fragment samplers the renderer's worst permutation needs in each tier: base colour,
// metallic-roughness/ORM, normal, emissive, lightmap 0, lightmap 1, environment (sky specular)
// = 7, plus the shadow map in StaticEsm and StaticHard = 8. The DF static shadow lives in the
// lightmap's spare channel and probe SH arrives as uniforms, so neither takes a unit.
// GLES2 budget 8.
int fragmentSamplersNeeded(ShadowTier tier);

}  // namespace glim::quality
