#include "platform/feature_probe.h"

#include "platform/gl.h"

namespace glim::platform {
namespace {

void clearErrors() {
  while (glGetError() != GL_NO_ERROR) {
  }
}

bool desktopContext() {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return version != nullptr && version[0] >= '0' && version[0] <= '9';
}

// attachment: GL_COLOR_ATTACHMENT0 or GL_DEPTH_ATTACHMENT.
bool textureIsRenderable(const TextureFormat& format, GLenum attachment) {
  clearErrors();
  GLint previousFramebuffer = 0, previousTexture = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);

  GLuint texture = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  // Nearest filtering: OES_depth_texture and unfiltered float formats make a
  // linearly filtered texture incomplete, which is not what is probed here.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(format.internalFormat), 4, 4, 0, format.format,
               format.type, nullptr);
  bool ok = glGetError() == GL_NO_ERROR;

  if (ok) {
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
    if (attachment == GL_DEPTH_ATTACHMENT && desktopContext() && glDrawBuffers != nullptr) {
      // Desktop GL before 4.1 calls a depth-only FBO incomplete unless its
      // draw and read buffers are GL_NONE.
      const GLenum none = GL_NONE;
      glDrawBuffers(1, &none);
      glReadBuffer(GL_NONE);
    }
    ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (ok) {
      glClear(attachment == GL_DEPTH_ATTACHMENT ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT);
      ok = glGetError() == GL_NO_ERROR;
    }
  }

  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFramebuffer));
  glBindTexture(GL_TEXTURE_2D, GLuint(previousTexture));
  if (framebuffer != 0) glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
  clearErrors();
  return ok;
}

}  // namespace

TextureFormat halfFloatColorFormat(Api api) {
  if (api == Api::GL3) return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
  return {GL_RGBA, GL_RGBA, GL_HALF_FLOAT_OES};
}

TextureFormat floatColorFormat(Api api) {
  if (api == Api::GL3) return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
  return {GL_RGBA, GL_RGBA, GL_FLOAT};
}

TextureFormat depthTextureFormat(Api api) {
  if (api == Api::GL3) return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
  return {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
}

bool colorTextureIsRenderable(const TextureFormat& format) {
  return textureIsRenderable(format, GL_COLOR_ATTACHMENT0);
}

bool depthTextureIsRenderable(const TextureFormat& format) {
  return textureIsRenderable(format, GL_DEPTH_ATTACHMENT);
}

bool fragmentShaderCompiles(const char* source) {
  clearErrors();
  GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
  if (shader == 0) return false;
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  glDeleteShader(shader);
  clearErrors();
  return compiled == GL_TRUE;
}

}  // namespace glim::platform
