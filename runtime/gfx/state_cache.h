// A small GL state cache: the fixed-function state of a pass (blend, depth,
// culling, winding), the program, the framebuffer and the texture bound to each
// unit. A call whose value equals the cached one issues no GL call. The cache
// only knows what went through it: after other code touched GL (a caller's own
// drawing between frames), invalidate() makes the next call of each kind issue
// its GL call again.
#pragma once

#include <array>
#include <cstddef>

#include "platform/gl.h"

namespace glim::gfx {

struct PipelineState {
  bool blend = false;        // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA when on
  bool depthTest = false;
  bool depthWrite = true;
  GLenum depthFunc = GL_LESS;
  bool cullFace = false;     // culls GL_BACK when on
  GLenum frontFace = GL_CCW;
  bool operator==(const PipelineState&) const = default;
};

// What GL reports now (glIsEnabled / glGet), for tests and checks.
PipelineState readPipelineState();
GLuint readCurrentProgram();
GLuint readFramebufferBinding();
GLuint readTextureBinding(int unit);  // leaves the active unit as it found it

class StateCache {
 public:
  static constexpr int kUnits = 16;

  void invalidate();
  void apply(const PipelineState& s);
  void useProgram(GLuint program);
  void bindFramebuffer(GLuint framebuffer);
  void viewport(int x, int y, int width, int height);
  void bindTexture(int unit, GLuint texture);
  void activeUnit(int unit);  // glActiveTexture, for code after the cache's user

  const PipelineState& pipeline() const { return state_; }
  GLuint program() const { return program_; }
  GLuint framebuffer() const { return framebuffer_; }
  // Whether the cache has bound `unit` since invalidate(), and what.
  bool knowsTexture(int unit) const { return unit >= 0 && unit < kUnits && textureKnown_[std::size_t(unit)]; }
  GLuint texture(int unit) const { return knowsTexture(unit) ? textures_[std::size_t(unit)] : 0; }
  int glCalls() const { return calls_; }  // GL calls issued through the cache

 private:
  // Whether each value mirrors GL (false after invalidate(), until the next call sets it).
  bool pipelineKnown_ = false, programKnown_ = false, framebufferKnown_ = false, viewportKnown_ = false;
  PipelineState state_;
  GLuint program_ = 0, framebuffer_ = 0;
  std::array<int, 4> viewport_{};
  std::array<GLuint, kUnits> textures_{};
  std::array<bool, kUnits> textureKnown_{};
  int activeUnit_ = -1;
  int calls_ = 0;
};

}  // namespace glim::gfx
