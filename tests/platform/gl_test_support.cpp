#include "tests/platform/gl_test_support.h"

namespace glim::test {
namespace {

GLuint compile(GLenum stage, const std::string& source, std::string* log) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  char buffer[2048] = {};
  glGetShaderInfoLog(shader, sizeof buffer, nullptr, buffer);
  *log += std::string(stage == GL_VERTEX_SHADER ? "vertex: " : "fragment: ") + buffer;
  glDeleteShader(shader);
  return 0;
}

}  // namespace

GLuint linkProgram(const std::string& vertex, const std::string& fragment, std::string* log) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, log);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, log);
  if (vs == 0 || fs == 0) {
    if (vs != 0) glDeleteShader(vs);
    if (fs != 0) glDeleteShader(fs);
    return 0;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glBindAttribLocation(program, 0, "position");
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  char buffer[2048] = {};
  glGetProgramInfoLog(program, sizeof buffer, nullptr, buffer);
  *log += std::string("link: ") + buffer;
  glDeleteProgram(program);
  return 0;
}

std::string positionVertexShader(platform::Api api) {
  if (api == platform::Api::GL3)
    return "#version 330 core\nin vec3 position;\n"
           "void main() { gl_Position = vec4(position, 1.0); }\n";
  return "#version 100\nattribute vec3 position;\n"
         "void main() { gl_Position = vec4(position, 1.0); }\n";
}

std::string colorFragmentShader(platform::Api api) {
  if (api == platform::Api::GL3)
    return "#version 330 core\nuniform vec4 color;\nout vec4 fragColor;\n"
           "void main() { fragColor = color; }\n";
  return "#version 100\nprecision mediump float;\nuniform vec4 color;\n"
         "void main() { gl_FragColor = color; }\n";
}

std::string sampleFragmentShader(platform::Api api) {
  if (api == platform::Api::GL3)
    return "#version 330 core\nuniform sampler2D image;\nuniform float scale;\n"
           "uniform vec2 size;\nout vec4 fragColor;\n"
           "void main() { fragColor = texture(image, gl_FragCoord.xy / size) * scale; }\n";
  return "#version 100\nprecision highp float;\nuniform sampler2D image;\n"
         "uniform float scale;\nuniform vec2 size;\n"
         "void main() { gl_FragColor = texture2D(image, gl_FragCoord.xy / size) * scale; }\n";
}

void drawTriangle(platform::Api api, GLuint program, const float (&xyz)[9]) {
  GLuint vertexArray = 0, buffer = 0;
  if (api == platform::Api::GL3) {
    glGenVertexArrays(1, &vertexArray);
    glBindVertexArray(vertexArray);
  }
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof xyz, xyz, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glUseProgram(program);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(1, &buffer);
  if (api == platform::Api::GL3) {
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vertexArray);
  }
}

void drawFullscreen(platform::Api api, GLuint program, float z) {
  const float xyz[9] = {-1.0f, -1.0f, z, 3.0f, -1.0f, z, -1.0f, 3.0f, z};
  drawTriangle(api, program, xyz);
}

ColorTarget makeRgba8Target(int width, int height) {
  ColorTarget target;
  target.width = width;
  target.height = height;
  glGenTextures(1, &target.texture);
  glBindTexture(GL_TEXTURE_2D, target.texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &target.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.texture, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) destroyTarget(target);
  glViewport(0, 0, width, height);
  return target;
}

void destroyTarget(ColorTarget& target) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (target.framebuffer != 0) glDeleteFramebuffers(1, &target.framebuffer);
  if (target.texture != 0) glDeleteTextures(1, &target.texture);
  target.framebuffer = target.texture = 0;
}

std::vector<std::uint8_t> readRgba8(int width, int height) {
  std::vector<std::uint8_t> pixels(static_cast<size_t>(width) * static_cast<size_t>(height) * 4u);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

}  // namespace glim::test
