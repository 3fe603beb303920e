// EGL providers: Mesa's surfaceless platform, EGL devices (EXT_platform_device)
// and the default display. All three share config, context and surface set-up;
// they differ only in how the EGLDisplay is obtained.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "platform/context_providers.h"

namespace glim::platform::detail {
namespace {

const char* eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
    default: return "unknown EGL error";
  }
}

std::string eglFailure(const char* what) {
  return std::string(what) + " failed (" + eglErrorName(eglGetError()) + ")";
}

bool hasToken(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[n] == '\0' || p[n] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

// Displays are initialised once and never terminated. eglGetPlatformDisplay
// hands every caller the same EGLDisplay and eglTerminate ends it for all of
// them, so terminating with one context would break another; and terminating
// the last unloads Mesa's driver (dlclose), which costs a driver reload on the
// next context and leaves LeakSanitizer unable to attribute Mesa's own leaks.
class EglContext final : public HeadlessContext {
 public:
  EglContext(Provider provider, Api api, int width, int height)
      : HeadlessContext(width, height), provider_(provider), api_(api) {}

  ~EglContext() override {
    releaseCurrent();
    if (display_ == EGL_NO_DISPLAY) return;
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  }

  Api api() const override { return api_; }
  Provider provider() const override { return provider_; }
  std::string platformInfo() const override { return info_; }

  // Initialises `display` and makes a context of api_ on it (current).
  Status open(EGLDisplay display, const std::string& where, bool debug) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return makeError(eglFailure("eglInitialize"));
    display_ = display;

    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    const bool egl15 = major > 1 || (major == 1 && minor >= 5);
    const bool createContextExt = egl15 || hasToken(extensions, "EGL_KHR_create_context");
    if (api_ == Api::GL3 && !createContextExt)
      return makeError("EGL " + std::to_string(major) + "." + std::to_string(minor) +
                       " without EGL_KHR_create_context cannot ask for a 3.3 core context");

    if (!eglBindAPI(api_ == Api::GL3 ? EGL_OPENGL_API : EGL_OPENGL_ES_API))
      return makeError(eglFailure(api_ == Api::GL3 ? "eglBindAPI(EGL_OPENGL_API)"
                                                   : "eglBindAPI(EGL_OPENGL_ES_API)"));

    // Rendering goes to the caller's FBOs, so a context without any surface
    // is preferred; a WxH pbuffer where the display cannot do that.
    const bool noSurface = provider_ != Provider::EglDefaultDisplay &&
                           hasToken(extensions, "EGL_KHR_surfaceless_context");
    const EGLint renderable = api_ == Api::GL3 ? EGL_OPENGL_BIT : EGL_OPENGL_ES2_BIT;
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, noSurface ? 0 : EGL_PBUFFER_BIT,
                                    EGL_RENDERABLE_TYPE, renderable,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                    EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &configCount))
      return makeError(eglFailure("eglChooseConfig"));
    if (configCount == 0)
      return makeError(std::string("no RGBA8 EGL config with ") +
                       (api_ == Api::GL3 ? "EGL_OPENGL_BIT" : "EGL_OPENGL_ES2_BIT") +
                       (noSurface ? "" : " and EGL_PBUFFER_BIT"));

    std::vector<EGLint> contextAttribs;
    if (api_ == Api::GL3) {
      contextAttribs = {EGL_CONTEXT_MAJOR_VERSION_KHR, 3, EGL_CONTEXT_MINOR_VERSION_KHR, 3,
                        EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR};
    } else {
      contextAttribs = {EGL_CONTEXT_CLIENT_VERSION, 2};
    }
    if (debug && createContextExt) {
      contextAttribs.push_back(EGL_CONTEXT_FLAGS_KHR);
      contextAttribs.push_back(EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR);
    }
    contextAttribs.push_back(EGL_NONE);
    context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs.data());
    if (context_ == EGL_NO_CONTEXT)
      return makeError(eglFailure(api_ == Api::GL3 ? "eglCreateContext(GL 3.3 core)"
                                                   : "eglCreateContext(ES 2.0)"));

    if (!noSurface) {
      const EGLint pbufferAttribs[] = {EGL_WIDTH, width(), EGL_HEIGHT, height(), EGL_NONE};
      surface_ = eglCreatePbufferSurface(display, config, pbufferAttribs);
      if (surface_ == EGL_NO_SURFACE)
        return makeError(eglFailure(("eglCreatePbufferSurface(" + std::to_string(width()) + "x" +
                                     std::to_string(height()) + ")").c_str()));
    }
    if (!bindNative()) return makeError(eglFailure("eglMakeCurrent"));

    const char* vendor = eglQueryString(display, EGL_VENDOR);
    std::ostringstream info;
    info << "EGL " << major << "." << minor << " (" << (vendor ? vendor : "?") << "), " << where
         << ", " << (noSurface ? "no surface" : "pbuffer " + std::to_string(width()) + "x" +
                                                    std::to_string(height()));
    info_ = info.str();
    return {};
  }

 protected:
  bool bindNative() override {
    return eglMakeCurrent(display_, surface_, surface_, context_) == EGL_TRUE;
  }
  void unbindNative() override {
    // Releasing acts on the thread's bound API, so bind ours first.
    eglBindAPI(api_ == Api::GL3 ? EGL_OPENGL_API : EGL_OPENGL_ES_API);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  void* getProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }

 private:
  Provider provider_;
  Api api_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string info_;
};

const char* clientExtensions() {
  // Null (EGL_BAD_DISPLAY) where EGL_EXT_client_extensions is missing.
  const char* list = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (list == nullptr) eglGetError();
  return list;
}

Result<std::unique_ptr<HeadlessContext>> openOn(EGLDisplay display, const std::string& where,
                                                Provider provider, Api api,
                                                const ContextOptions& options) {
  auto context = std::make_unique<EglContext>(provider, api, options.width, options.height);
  Status opened = context->open(display, where, options.debug);
  if (!opened) return opened.error();
  return std::unique_ptr<HeadlessContext>(std::move(context));
}

Result<std::unique_ptr<HeadlessContext>> createSurfaceless(Api api, const ContextOptions& options) {
  if (!hasToken(clientExtensions(), "EGL_MESA_platform_surfaceless"))
    return makeError("EGL_MESA_platform_surfaceless is not among the EGL client extensions");
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                             nullptr);
  if (display == EGL_NO_DISPLAY) return makeError(eglFailure("eglGetPlatformDisplay(surfaceless)"));
  return openOn(display, "surfaceless platform", Provider::EglSurfaceless, api, options);
}

Result<std::unique_ptr<HeadlessContext>> createOnDevice(Api api, const ContextOptions& options) {
  const char* client = clientExtensions();
  if (!hasToken(client, "EGL_EXT_device_enumeration") && !hasToken(client, "EGL_EXT_device_base"))
    return makeError("EGL_EXT_device_enumeration is not among the EGL client extensions");
  if (!hasToken(client, "EGL_EXT_platform_device"))
    return makeError("EGL_EXT_platform_device is not among the EGL client extensions");
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (queryDevices == nullptr || queryDeviceString == nullptr)
    return makeError("eglQueryDevicesEXT / eglQueryDeviceStringEXT not found");

  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count)) return makeError(eglFailure("eglQueryDevicesEXT"));
  if (count == 0) return makeError("eglQueryDevicesEXT lists no device");
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (!queryDevices(count, devices.data(), &count))
    return makeError(eglFailure("eglQueryDevicesEXT"));

  std::string failures;
  for (EGLint i = 0; i < count; ++i) {
    const char* file = queryDeviceString(devices[i], EGL_DRM_DEVICE_FILE_EXT);
    if (file == nullptr) eglGetError();  // a software device has no DRM file
    const char* exts = queryDeviceString(devices[i], EGL_EXTENSIONS);
    std::string where = "device " + std::to_string(i) + " (" +
                        (file ? std::string(file)
                              : (hasToken(exts, "EGL_MESA_device_software") ? "software"
                                                                            : "no DRM file")) +
                        ")";
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (display == EGL_NO_DISPLAY) {
      failures += (failures.empty() ? "" : ", ") + where + ": " +
                  eglFailure("eglGetPlatformDisplay(device)");
      continue;
    }
    auto context = openOn(display, where, Provider::EglDevice, api, options);
    if (context) return context;
    failures += (failures.empty() ? "" : ", ") + where + ": " + context.message();
  }
  return makeError(failures);
}

Result<std::unique_ptr<HeadlessContext>> createOnDefaultDisplay(Api api,
                                                                const ContextOptions& options) {
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY) return makeError(eglFailure("eglGetDisplay(EGL_DEFAULT_DISPLAY)"));
  return openOn(display, "default display", Provider::EglDefaultDisplay, api, options);
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> createEglContext(Provider provider, Api api,
                                                          const ContextOptions& options) {
  switch (provider) {
    case Provider::EglSurfaceless: return createSurfaceless(api, options);
    case Provider::EglDevice: return createOnDevice(api, options);
    case Provider::EglDefaultDisplay: return createOnDefaultDisplay(api, options);
    case Provider::OSMesa: break;
  }
  return makeError("not an EGL provider");
}

}  // namespace glim::platform::detail
