// Textures and render targets from a description (sokol-style: a zeroed desc
// with defaults, one call). The GL internal format, format and type of every
// texture glim makes are chosen here, per feature level, in one table
// (textureFormat): GL3 uses sized formats (RGBA8, R32F, R16F, DEPTH_COMPONENT24),
// GLES2 the unsized ES 2.0 ones plus the queried extensions' types
// (GL_HALF_FLOAT_OES, GL_FLOAT, OES_depth_texture).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "platform/gl.h"
#include "platform/result.h"
#include "runtime/gfx/feature_level.h"
#include "runtime/gfx/gl_objects.h"

namespace glim::gfx {

enum class PixelFormat {
  Rgba8,    // material textures, lightmaps, environment, packed shadow maps, colour targets
  Float32,  // one float channel (GL3: R32F; GLES2: RGBA + OES_texture_float)
  Half16,   // one half-float channel (GL3: R16F; GLES2: RGBA + OES_texture_half_float)
  Depth,    // depth texture (GL3: DEPTH_COMPONENT24; GLES2: OES_depth_texture)
};

enum class Filter { Nearest, Linear };

struct TextureDesc {
  int width = 0, height = 0;
  PixelFormat format = PixelFormat::Rgba8;
  // Levels in `data`, largest first, tightly packed (1 = no mips). With more than
  // one the minification filter is trilinear.
  int mipCount = 1;
  const void* data = nullptr;  // null: storage only (a render target)
  Filter filter = Filter::Linear;
  bool repeat = false;         // else clamp to edge
  bool depthCompare = false;   // Depth on GL3: the sampler compares (sampler2DShadow, LEQUAL)
};

struct GlTextureFormat {
  GLint internalFormat = 0;
  GLenum format = 0;
  GLenum type = 0;
  int bytesPerTexel = 0;  // of the upload layout (`data`)
};

// The table: what glTexImage2D gets for a pixel format on a feature level.
GlTextureFormat textureFormat(FeatureLevel level, PixelFormat format);

// Creates, uploads, sets filtering and wrapping; leaves GL_TEXTURE_2D of the
// active unit unbound.
Texture createTexture(FeatureLevel level, const TextureDesc& desc);

// A depth renderbuffer: DEPTH_COMPONENT24 where `depth24` (GL3 core, OES_depth24),
// else DEPTH_COMPONENT16.
Renderbuffer createDepthRenderbuffer(int width, int height, bool depth24);

struct FramebufferDesc {
  GLuint color = 0;         // a colour texture, or 0 (depth-only target)
  GLuint depthTexture = 0;  // a Depth texture, or 0
  GLuint depthBuffer = 0;   // a depth renderbuffer, or 0
};

// Attaches and checks completeness; the error names `what` and the status.
Result<Framebuffer> createFramebuffer(FeatureLevel level, const FramebufferDesc& desc, const std::string& what);

}  // namespace glim::gfx
