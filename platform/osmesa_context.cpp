// OSMesa provider: Mesa's off-screen renderer drawing into a client-memory
// RGBA8 buffer. It makes desktop contexts only, so GLES2 here is a desktop
// compatibility profile with ARB_ES2_compatibility (see context.h); GL3 is a
// 3.3 core profile.
// glcorearb.h (through context_providers.h) before osmesa.h: the legacy
// <GL/gl.h> that osmesa.h pulls in would otherwise hide glcorearb's GL 1.x
// pointer types from gl_functions.h.
#include "platform/context_providers.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace glim::platform::detail {
namespace {

// Mesa 22's OSMesa dereferences a null screen (and crashes) when
// GALLIUM_DRIVER names a driver it does not have, where EGL fails cleanly.
// These are the software drivers OSMesa can run on.
bool galliumDriverUsable(std::string* why) {
  const char* name = std::getenv("GALLIUM_DRIVER");
  if (name == nullptr || name[0] == '\0') return true;
  for (const char* known : {"llvmpipe", "softpipe", "swr", "zink", "virpipe", "d3d12"})
    if (std::strcmp(name, known) == 0) return true;
  *why = std::string("GALLIUM_DRIVER=") + name +
         " names no software driver OSMesa can use (llvmpipe, softpipe, ...)";
  return false;
}

class OsMesaContext final : public HeadlessContext {
 public:
  OsMesaContext(Api api, int width, int height) : HeadlessContext(width, height), api_(api) {}

  ~OsMesaContext() override {
    releaseCurrent();
    if (context_ != nullptr) OSMesaDestroyContext(context_);
  }

  Api api() const override { return api_; }
  Provider provider() const override { return Provider::OSMesa; }
  std::string platformInfo() const override { return info_; }

  Status open() {
    std::string why;
    if (!galliumDriverUsable(&why)) return makeError(why);
    // GLES2 needs vertex array object 0 and client-side state as ES 2.0 has
    // them, which only the compatibility profile keeps.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, api_ == Api::GL3 ? OSMESA_CORE_PROFILE
                                                            : OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, api_ == Api::GL3 ? 3 : 2,
                           OSMESA_CONTEXT_MINOR_VERSION, api_ == Api::GL3 ? 3 : 0,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr)
      return makeError(api_ == Api::GL3
                           ? "OSMesaCreateContextAttribs(3.3 core) failed"
                           : "OSMesaCreateContextAttribs(2.0 compatibility) failed");

    GLint maxWidth = 0, maxHeight = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxWidth);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxHeight);
    if (width() > maxWidth || height() > maxHeight)
      return makeError(std::to_string(width()) + "x" + std::to_string(height()) +
                       " exceeds OSMesa's largest buffer, " + std::to_string(maxWidth) + "x" +
                       std::to_string(maxHeight));
    buffer_.assign(static_cast<size_t>(width()) * static_cast<size_t>(height()) * 4u, 0);
    if (!bindNative()) return makeError("OSMesaMakeCurrent failed");

    std::ostringstream info;
    info << "OSMesa, " << (api_ == Api::GL3 ? "core" : "compatibility") << " profile, buffer "
         << width() << "x" << height();
    info_ = info.str();
    return {};
  }

 protected:
  bool bindNative() override {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width(), height()) ==
           GL_TRUE;
  }
  void unbindNative() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
  void* getProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }

 private:
  Api api_;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::string info_;
};

}  // namespace

Result<std::unique_ptr<HeadlessContext>> createOsMesaContext(Api api,
                                                             const ContextOptions& options) {
  auto context = std::make_unique<OsMesaContext>(api, options.width, options.height);
  Status opened = context->open();
  if (!opened) return opened.error();
  return std::unique_ptr<HeadlessContext>(std::move(context));
}

}  // namespace glim::platform::detail
