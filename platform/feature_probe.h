// Probes that find a feature by trying it on the current context, for the
// capabilities extension strings do not settle: whether a texture format can
// be rendered to (FBO completeness plus a clear without error), and whether a
// shader using an ESSL extension compiles.
#pragma once

#include "platform/context.h"
#include "platform/gl_functions.h"

namespace glim::platform {

struct TextureFormat {
  GLenum internalFormat;
  GLenum format;
  GLenum type;
};

// The formats glim's code for `api` uses for each kind of render target.
// GLES2 spells them as ES 2.0 extensions do (unsized internal formats,
// GL_HALF_FLOAT_OES); GL3 uses sized formats.
TextureFormat halfFloatColorFormat(Api api);
TextureFormat floatColorFormat(Api api);
TextureFormat depthTextureFormat(Api api);

// Creates a 4x4 texture of `format`, attaches it to a new FBO (as the only
// attachment) and reports whether the FBO is complete and can be cleared.
// Restores the FBO and texture bindings it changes; deletes what it made.
bool colorTextureIsRenderable(const TextureFormat& format);
bool depthTextureIsRenderable(const TextureFormat& format);

// Whether a fragment shader with this source compiles on the current context.
bool fragmentShaderCompiles(const char* source);

}  // namespace glim::platform
