// The GL calls of a frame that are not state: clears, uniform values, the end
// of a frame, read-back and the error flag. Thin on purpose — each is one GL
// call — so the passes in runtime/render/ say what they do without GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "platform/gl.h"

namespace glim::gfx {

// Clears colour to `color` and depth to 1 (depth writes must be on).
void clearColorDepth(const glm::vec4& color);
void finish();
// RGBA8 rows of the bound framebuffer, bottom-up as GL returns them.
std::vector<uint8_t> readPixelsRgba8(GLuint framebuffer, int width, int height);
// Every pending GL error, "0x0502" or "0x0502, 0x0501"; empty when none.
std::string takeGlErrors();

// Uniform values; a location of -1 (not active in the permutation) is ignored by GL.
inline void setUniform(GLint loc, float v) { glUniform1f(loc, v); }
inline void setUniform(GLint loc, const glm::vec2& v) { glUniform2fv(loc, 1, glm::value_ptr(v)); }
inline void setUniform(GLint loc, const glm::vec3& v) { glUniform3fv(loc, 1, glm::value_ptr(v)); }
inline void setUniform(GLint loc, const glm::vec4& v) { glUniform4fv(loc, 1, glm::value_ptr(v)); }
inline void setUniform(GLint loc, const glm::mat3& m) { glUniformMatrix3fv(loc, 1, GL_FALSE, glm::value_ptr(m)); }
inline void setUniform(GLint loc, const glm::mat4& m) { glUniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(m)); }
inline void setUniformArray(GLint loc, const float* v, int count) { glUniform1fv(loc, count, v); }

}  // namespace glim::gfx
