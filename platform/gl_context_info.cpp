#include "platform/gl_context_info.h"

#include <cstdio>
#include <cstring>
#include <sstream>

#include "platform/gl.h"

namespace glim::platform {

GlVersion parseGlVersion(const char* versionString) {
  GlVersion version;
  if (versionString == nullptr) return version;
  const char* p = versionString;
  const char* esPrefix = "OpenGL ES ";
  if (std::strncmp(p, esPrefix, std::strlen(esPrefix)) == 0) {
    version.es = true;
    p += std::strlen(esPrefix);
  } else if (std::strncmp(p, "OpenGL ES-", 10) == 0) {
    // ES 1.x profiles ("OpenGL ES-CM 1.1"): ES, but not one glim can use.
    version.es = true;
    p = std::strchr(p + 10, ' ');
    if (p == nullptr) return version;
    ++p;
  }
  int major = 0, minor = 0;
  if (std::sscanf(p, "%d.%d", &major, &minor) == 2) {
    version.major = major;
    version.minor = minor;
  }
  return version;
}

GlVersion currentGlVersion() {
  return parseGlVersion(reinterpret_cast<const char*>(glGetString(GL_VERSION)));
}

std::vector<std::string> currentGlExtensions() {
  std::vector<std::string> names;
  const GlVersion version = currentGlVersion();
  if (!version.es && version.major >= 3) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
      const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
      if (name != nullptr) names.emplace_back(name);
    }
    return names;
  }
  const auto* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (list == nullptr) return names;
  std::istringstream words(list);
  for (std::string word; words >> word;) names.push_back(word);
  return names;
}

bool currentContextIsCoreProfile() {
  const GlVersion version = currentGlVersion();
  if (version.es || version.major * 10 + version.minor < 32) return false;
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
}

}  // namespace glim::platform
