#include "runtime/gfx/state_cache.h"

namespace glim::gfx {
namespace {

void setEnabled(GLenum cap, bool on) {
  if (on)
    glEnable(cap);
  else
    glDisable(cap);
}

}  // namespace

PipelineState readPipelineState() {
  PipelineState s;
  s.blend = glIsEnabled(GL_BLEND) == GL_TRUE;
  s.depthTest = glIsEnabled(GL_DEPTH_TEST) == GL_TRUE;
  GLboolean mask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
  s.depthWrite = mask == GL_TRUE;
  GLint v = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &v);
  s.depthFunc = GLenum(v);
  s.cullFace = glIsEnabled(GL_CULL_FACE) == GL_TRUE;
  glGetIntegerv(GL_FRONT_FACE, &v);
  s.frontFace = GLenum(v);
  return s;
}

GLuint readCurrentProgram() {
  GLint v = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &v);
  return GLuint(v);
}

GLuint readFramebufferBinding() {
  GLint v = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
  return GLuint(v);
}

GLuint readTextureBinding(int unit) {
  GLint active = 0, v = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  glActiveTexture(GLenum(active));
  return GLuint(v);
}

void StateCache::invalidate() {
  pipelineKnown_ = programKnown_ = framebufferKnown_ = viewportKnown_ = false;
  textureKnown_.fill(false);
  activeUnit_ = -1;
}

void StateCache::apply(const PipelineState& s) {
  const bool all = !pipelineKnown_;
  if (all || s.blend != state_.blend) {
    setEnabled(GL_BLEND, s.blend);
    if (s.blend) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    ++calls_;
  }
  if (all || s.depthTest != state_.depthTest) setEnabled(GL_DEPTH_TEST, s.depthTest), ++calls_;
  if (all || s.depthWrite != state_.depthWrite) glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE), ++calls_;
  if (all || s.depthFunc != state_.depthFunc) glDepthFunc(s.depthFunc), ++calls_;
  if (all || s.cullFace != state_.cullFace) {
    setEnabled(GL_CULL_FACE, s.cullFace);
    if (all) glCullFace(GL_BACK);
    ++calls_;
  }
  if (all || s.frontFace != state_.frontFace) glFrontFace(s.frontFace), ++calls_;
  state_ = s;
  pipelineKnown_ = true;
}

void StateCache::useProgram(GLuint program) {
  if (programKnown_ && program == program_) return;
  glUseProgram(program);
  ++calls_;
  program_ = program;
  programKnown_ = true;
}

void StateCache::bindFramebuffer(GLuint framebuffer) {
  if (framebufferKnown_ && framebuffer == framebuffer_) return;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  ++calls_;
  framebuffer_ = framebuffer;
  framebufferKnown_ = true;
}

void StateCache::viewport(int x, int y, int width, int height) {
  const std::array<int, 4> v{x, y, width, height};
  if (viewportKnown_ && v == viewport_) return;
  glViewport(x, y, width, height);
  ++calls_;
  viewport_ = v;
  viewportKnown_ = true;
}

void StateCache::bindTexture(int unit, GLuint texture) {
  if (unit < 0 || unit >= kUnits) return;
  const size_t u = size_t(unit);
  if (textureKnown_[u] && textures_[u] == texture) return;
  activeUnit(unit);
  glBindTexture(GL_TEXTURE_2D, texture);
  ++calls_;
  textures_[u] = texture;
  textureKnown_[u] = true;
}

void StateCache::activeUnit(int unit) {
  if (activeUnit_ == unit) return;
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  activeUnit_ = unit;
  ++calls_;
}

}  // namespace glim::gfx
