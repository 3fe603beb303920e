#include "runtime/gfx/texture.h"

#include <algorithm>
#include <cstdio>

namespace glim::gfx {

GlTextureFormat textureFormat(FeatureLevel level, PixelFormat format) {
  const bool gl3 = level == FeatureLevel::Gl3;
  switch (format) {
    case PixelFormat::Rgba8: return {gl3 ? GL_RGBA8 : GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE, 4};
    case PixelFormat::Float32:
      return gl3 ? GlTextureFormat{GL_R32F, GL_RED, GL_FLOAT, 4} : GlTextureFormat{GL_RGBA, GL_RGBA, GL_FLOAT, 16};
    case PixelFormat::Half16:
      return gl3 ? GlTextureFormat{GL_R16F, GL_RED, GL_HALF_FLOAT, 2}
                 : GlTextureFormat{GL_RGBA, GL_RGBA, GL_HALF_FLOAT_OES, 8};
    case PixelFormat::Depth:
      return {gl3 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4};
  }
  return {};
}

Texture createTexture(FeatureLevel level, const TextureDesc& desc) {
  const GlTextureFormat f = textureFormat(level, desc.format);
  Texture tex = makeTexture();
  glBindTexture(GL_TEXTURE_2D, tex.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int levels = std::max(1, desc.mipCount);
  const auto* bytes = static_cast<const uint8_t*>(desc.data);
  size_t offset = 0;
  for (int l = 0; l < levels; ++l) {
    const GLsizei w = std::max(1, desc.width >> l), h = std::max(1, desc.height >> l);
    glTexImage2D(GL_TEXTURE_2D, l, f.internalFormat, w, h, 0, f.format, f.type, bytes ? bytes + offset : nullptr);
    offset += size_t(w) * size_t(h) * size_t(f.bytesPerTexel);
  }
  // GLES2 has no GL_TEXTURE_MAX_LEVEL; a single-level texture there is complete
  // because its minification filter takes no mips.
  if (level == FeatureLevel::Gl3) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
  const GLint mag = desc.filter == Filter::Linear ? GL_LINEAR : GL_NEAREST;
  const GLint min = levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : mag;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
  const GLint wrap = desc.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  if (desc.depthCompare && desc.format == PixelFormat::Depth && level == FeatureLevel::Gl3) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

Renderbuffer createDepthRenderbuffer(int width, int height, bool depth24) {
  Renderbuffer rb = makeRenderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.get());
  glRenderbufferStorage(GL_RENDERBUFFER, depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return rb;
}

Result<Framebuffer> createFramebuffer(FeatureLevel level, const FramebufferDesc& desc, const std::string& what) {
  Framebuffer fbo = makeFramebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  if (desc.color) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, desc.color, 0);
  if (desc.depthTexture)
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, desc.depthTexture, 0);
  if (desc.depthBuffer) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, desc.depthBuffer);
  if (!desc.color && level == FeatureLevel::Gl3) {
    // A depth-only target draws and reads no colour (GL3 would call it incomplete).
    GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char b[16];
    std::snprintf(b, sizeof b, "%04X", status);
    return makeError(what + " is not renderable on this device: framebuffer status 0x" + b);
  }
  return fbo;
}

}  // namespace glim::gfx
