// Headless GL contexts: EGL on Mesa's surfaceless platform first, then the
// other EGL paths, then OSMesa. Rendering goes to framebuffer objects the
// caller makes; a context's own default framebuffer (where it has one) is
// only the WxH of ContextOptions and is never read by glim.
//
// What each Api means:
//  - GL3: a 3.3 core profile context (the driver may return a later core
//    version). Code uses GLSL 330 and GL 3.3 core entry points.
//  - GLES2: on EGL, an OpenGL ES 2.0 context (Mesa returns ES 3.2; glim still
//    uses the ES 2.0 API and ESSL 1.00 only). OSMesa cannot make ES contexts,
//    so there GLES2 is a desktop *compatibility* profile context that has
//    GL_ARB_ES2_compatibility: `#version 100` shaders compile, vertex array
//    object 0 and the ES 2.0 entry points work as in ES. Its DeviceCaps say
//    es = false, and the ES extension booleans hold only what ES 2.0 code can
//    use there as written (see device_caps.h) — e.g. GL_HALF_FLOAT_OES
//    textures do not exist on a desktop context.
//
// createHeadlessContext returns a context that is current on the calling
// thread. A context may be made current on one thread at a time; contexts of
// different providers may live in one process (makeCurrent switches), and may
// be created and destroyed repeatedly.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/gl_functions.h"
#include "platform/result.h"

namespace glim::platform {

enum class Api { GLES2, GL3 };

enum class Provider {
  EglSurfaceless,     // eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)
  EglDevice,          // EGL_EXT_platform_device: first device that works
  EglDefaultDisplay,  // eglGetDisplay(EGL_DEFAULT_DISPLAY) + a WxH pbuffer
  OSMesa,             // Mesa's off-screen library, WxH client-memory buffer
};

struct ContextOptions {
  int width = 64;   // size of the context's own framebuffer, where it has one
  int height = 64;
  std::vector<Provider> order = {Provider::EglSurfaceless, Provider::EglDevice,
                                 Provider::EglDefaultDisplay, Provider::OSMesa};
  // Ask for a debug context and print the driver's KHR_debug messages to
  // stderr (where the context offers KHR_debug).
  bool debug = false;
};

class HeadlessContext {
 public:
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  virtual ~HeadlessContext();

  virtual Api api() const = 0;
  virtual Provider provider() const = 0;
  // The provider's command-line name: "egl-surfaceless", "egl-device",
  // "egl", "osmesa".
  const char* providerName() const;
  // One line on the window-system side: EGL version and vendor, device, ...
  virtual std::string platformInfo() const = 0;

  // Makes this context current on the calling thread and points platform/gl.h
  // at its functions. Releases another glim context current on this thread
  // first (EGL and OSMesa do not know about each other).
  bool makeCurrent();
  // Leaves no glim context current on this thread (if this one was).
  void releaseCurrent();
  bool isCurrent() const;

  const gl::Functions& functions() const { return functions_; }
  int width() const { return width_; }
  int height() const { return height_; }

 protected:
  HeadlessContext(int width, int height) : width_(width), height_(height) {}

  // The provider's side of makeCurrent/releaseCurrent.
  virtual bool bindNative() = 0;
  virtual void unbindNative() = 0;
  // The provider's GL entry point lookup, valid while the context is current.
  virtual void* getProcAddress(const char* name) const = 0;

 private:
  friend Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(
      Api api, const ContextOptions& options);
  // Loads the GL table and checks the context is what `api` promises.
  Status finish(Api api, const ContextOptions& options);

  gl::Functions functions_;
  int width_;
  int height_;
};

// Tries the providers of options.order in turn; the first that gives a
// working context of the requested Api wins (and is current). When all fail,
// the error names every provider tried and why it failed.
Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(Api api,
                                                               const ContextOptions& options = {});

// The glim context current on the calling thread, or null.
const HeadlessContext* currentHeadlessContext();

const char* apiName(Api api);            // "gles2", "gl3"
const char* providerName(Provider provider);
// Parses a provider's command-line name; false for an unknown name.
bool parseProvider(const std::string& name, Provider* out);
bool parseApi(const std::string& name, Api* out);

}  // namespace glim::platform
