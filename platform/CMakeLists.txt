# glim_platform: headless GL contexts (EGL surfaceless / device / default
# display, OSMesa), glim's own GL loader, DeviceCaps.
glim_add_library(glim_platform
  context.cpp
  egl_context.cpp
  osmesa_context.cpp
  gl_context_info.cpp
  feature_probe.cpp
  device_caps.cpp
  device_caps_format.cpp)
# platform/gl.h needs only headers (<GL/glcorearb.h>, in /usr/include): users
# call GL through the loaded table, never by linking libGL/libGLESv2.
target_link_libraries(glim_platform
  PRIVATE PkgConfig::EGL PkgConfig::OSMESA nlohmann_json::nlohmann_json)
