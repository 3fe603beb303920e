#include "runtime/gfx/commands.h"

#include <cstdio>

namespace glim::gfx {

void clearColorDepth(const glm::vec4& color) {
  glClearColor(color.r, color.g, color.b, color.a);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void finish() { glFinish(); }

std::vector<uint8_t> readPixelsRgba8(GLuint framebuffer, int width, int height) {
  std::vector<uint8_t> rows(size_t(width) * size_t(height) * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return rows;
}

std::string takeGlErrors() {
  std::string out;
  for (int i = 0; i < 16; ++i) {  // a lost context may report an error forever
    const GLenum err = glGetError();
    if (err == GL_NO_ERROR) break;
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", err);
    out += (out.empty() ? "" : ", ") + std::string(b);
  }
  return out;
}

}  // namespace glim::gfx
