// Small GL helpers for the platform tests: shader programs in either
// dialect, a triangle draw, RGBA8 targets and read-back. Call with a glim
// context current.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/context.h"
#include "platform/feature_probe.h"
#include "platform/gl.h"

namespace glim::test {

// Links a program from a vertex and fragment shader with attribute 0 bound to
// "position". Returns 0 and fills *log on failure.
GLuint linkProgram(const std::string& vertex, const std::string& fragment, std::string* log);

// Shader sources in the dialect of `api`: ESSL 1.00 for GLES2, GLSL 330 for GL3.
// positionShader: vec3 "position" passed through; uniform vec4 "color" output.
std::string positionVertexShader(platform::Api api);
std::string colorFragmentShader(platform::Api api);
// sampleFragmentShader: output = texture(uniform sampler2D "image", uv) * uniform float "scale",
// uv from gl_FragCoord / uniform vec2 "size".
std::string sampleFragmentShader(platform::Api api);

// Draws one triangle (3 xyz vertices) with `program`, through a vertex buffer
// (and a vertex array object on GL3, where core profiles require one).
void drawTriangle(platform::Api api, GLuint program, const float (&xyz)[9]);
// A triangle covering the whole viewport at NDC depth z.
void drawFullscreen(platform::Api api, GLuint program, float z = 0.0f);

struct ColorTarget {
  GLuint framebuffer = 0;
  GLuint texture = 0;
  int width = 0;
  int height = 0;
};
// An RGBA8 texture in a framebuffer object; framebuffer 0 if incomplete.
ColorTarget makeRgba8Target(int width, int height);
void destroyTarget(ColorTarget& target);

// Reads the bound framebuffer as RGBA8, rows bottom-up.
std::vector<std::uint8_t> readRgba8(int width, int height);

}  // namespace glim::test
