// DeviceCaps: what the current context can do, read once after creation.
// A plain copyable struct: the runtime resolves its feature level and shadow
// tier from it and may clamp it to a device profile; nobody re-probes GL.
//
// The extension booleans (`ext`) answer "may glim's code for this API rely on
// the feature, written as that API spells it":
//  - ES context: the extension is in the context's extension list.
//  - GL3 (desktop core): true where the feature is core in GL 3.3
//    (depth textures, float / half-float textures and colour buffers,
//    derivatives, 32-bit indices, shadow samplers, packed depth-stencil,
//    RGB8/RGBA8, VAOs, depth24, frag depth, RG textures, timer queries);
//    anisotropic filtering from its extension string.
//  - GLES2 emulated on a desktop context (OSMesa, see context.h): true where
//    ES 2.0 code for the extension works unchanged — the same enums or ESSL
//    1.00 syntax (depth textures, packed depth-stencil, 32-bit indices,
//    RGB8/RGBA8, depth24; derivatives, shadow samplers and frag depth only if
//    a `#version 100` shader using them compiles). Half-float and float
//    textures are false there: GL_HALF_FLOAT_OES is not a desktop enum, and
//    desktop GL may store unsized GL_RGBA/GL_FLOAT data at 8 bits.
// textureNpot: full non-power-of-two textures (mip chains and GL_REPEAT): core
// in GL3, GL_OES_texture_npot on ES and on the GLES2 emulation. Device profiles
// clamp it like the rest (runtime/quality/device_profile.h), so every decision
// that depends on it reads this field, never the extension string.
// The renderable* booleans are not read from strings: queryDeviceCaps makes
// the texture, attaches it to an FBO and checks completeness (see
// render_target_probe.h), using the formats the API's code would use.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "platform/context.h"

namespace glim::platform {

struct ExtensionSupport {
  bool OES_depth_texture = false;
  bool OES_depth24 = false;
  bool OES_packed_depth_stencil = false;
  bool OES_texture_half_float = false;
  bool OES_texture_half_float_linear = false;
  bool OES_texture_float = false;
  bool OES_texture_float_linear = false;
  bool EXT_color_buffer_half_float = false;
  bool EXT_color_buffer_float = false;
  bool OES_standard_derivatives = false;
  bool OES_element_index_uint = false;
  bool EXT_shadow_samplers = false;
  bool OES_rgb8_rgba8 = false;
  bool OES_vertex_array_object = false;
  bool EXT_frag_depth = false;
  bool EXT_texture_rg = false;
  bool EXT_texture_filter_anisotropic = false;
  bool EXT_disjoint_timer_query = false;  // ES name; on GL3, ARB_timer_query (core)
};

struct DeviceCaps {
  Api api = Api::GLES2;      // the API glim runs on this context
  bool es = false;           // the context is OpenGL ES (false: desktop GL)
  int majorVersion = 0;      // the context's actual version (Mesa: ES 3.2, 4.5 core)
  int minorVersion = 0;
  std::string glslVersion;   // GL_SHADING_LANGUAGE_VERSION
  std::string vendor;        // GL_VENDOR
  std::string renderer;      // GL_RENDERER
  std::string version;       // GL_VERSION

  int maxTextureSize = 0;
  int maxCubeMapTextureSize = 0;
  int maxRenderbufferSize = 0;
  int maxViewportWidth = 0;
  int maxViewportHeight = 0;
  int maxFragmentTextureUnits = 0;   // GL_MAX_TEXTURE_IMAGE_UNITS
  int maxVertexTextureUnits = 0;     // GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS
  int maxCombinedTextureUnits = 0;   // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS
  int maxVertexAttribs = 0;
  int maxVaryingVectors = 0;
  int maxVertexUniformVectors = 0;
  int maxFragmentUniformVectors = 0;
  int maxSamples = 0;                // 0 where the API has no multisampled FBOs
  float maxAnisotropy = 1.0f;        // 1 without anisotropic filtering

  // Fragment shader precision (glGetShaderPrecisionFormat; desktop: true).
  bool fragmentHighpFloat = false;
  bool fragmentHighpInt = false;
  int fragmentHighpFloatBits = 0;    // mantissa bits of highp float (0: none)
  int fragmentMediumpFloatBits = 0;

  std::vector<std::string> extensions;  // full names, "GL_OES_depth_texture"
  ExtensionSupport ext;

  // Found by creating the target and checking FBO completeness.
  bool renderableHalfFloat = false;     // RGBA half-float colour texture
  bool renderableFloat = false;         // RGBA 32-bit float colour texture
  bool renderableDepthTexture = false;  // depth texture as the only attachment

  bool textureNpot = false;             // see above

  bool hasExtension(std::string_view name) const;
};

// Fragment sampler budget of glim's feature levels, defined here once: GLES2 8
// (the ES 2.0 minimum of GL_MAX_TEXTURE_IMAGE_UNITS, what the iOS SGX GPUs
// have), GL3 16 (the GL 3.3 minimum). runtime/gfx and runtime/quality read these.
constexpr int kGles2FragmentSamplerBudget = 8;
constexpr int kGl3FragmentSamplerBudget = 16;
constexpr int fragmentSamplerBudget(Api api) {
  return api == Api::GL3 ? kGl3FragmentSamplerBudget : kGles2FragmentSamplerBudget;
}

// Queries the glim context current on this thread (for the Api it was made
// for). Leaves GL state as it found it apart from the error flag, which it
// clears. Without a current glim context it returns DeviceCaps{} (all zero).
DeviceCaps queryDeviceCaps();

std::string toJson(const DeviceCaps& caps);  // one JSON object, pretty-printed
std::string toText(const DeviceCaps& caps);  // aligned "name: value" lines

}  // namespace glim::platform
