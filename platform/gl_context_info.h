// What the current context says about itself: its version string parsed, and
// its extension list (read the way the context's profile allows). Shared by
// context creation (to check the context is what was asked for) and by
// queryDeviceCaps.
#pragma once

#include <string>
#include <vector>

namespace glim::platform {

struct GlVersion {
  bool es = false;  // "OpenGL ES x.y ..." rather than desktop "x.y ..."
  int major = 0;
  int minor = 0;
};

// Parses a GL_VERSION string: "OpenGL ES 3.2 Mesa 22.3.6" or
// "4.5 (Core Profile) Mesa 22.3.6". Zeros when it cannot.
GlVersion parseGlVersion(const char* versionString);

// On the current context: GL_VERSION parsed.
GlVersion currentGlVersion();
// On the current context: every extension name ("GL_OES_depth_texture").
// Uses glGetStringi on desktop 3.0+ (core profiles have no GL_EXTENSIONS
// string), the GL_EXTENSIONS string otherwise.
std::vector<std::string> currentGlExtensions();
bool currentContextIsCoreProfile();

}  // namespace glim::platform
