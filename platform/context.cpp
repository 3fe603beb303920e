// createHeadlessContext: the provider loop, GL table loading, and the checks
// that a context is what its Api promises. Provider back ends live in
// egl_context.cpp and osmesa_context.cpp.
#include "platform/context.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "platform/context_providers.h"
#include "platform/gl_context_info.h"
// Not platform/gl.h: the loader below needs the table's member names unmapped.
#include "platform/gl_functions.h"

namespace glim::platform {
namespace {

// The glim context current on this thread, whichever provider made it.
HeadlessContext*& currentContext() {
  static thread_local HeadlessContext* current = nullptr;
  return current;
}

const char* apiDescription(Api api) {
  return api == Api::GL3 ? "GL3 (OpenGL 3.3 core)" : "GLES2 (OpenGL ES 2.0)";
}

bool required(gl::Requirement requirement, Api api) {
  switch (requirement) {
    case gl::Requirement::Both: return true;
    case gl::Requirement::Es2: return api == Api::GLES2;
    case gl::Requirement::Gl3: return api == Api::GL3;
    case gl::Requirement::Opt: return false;
  }
  return false;
}

void APIENTRY printDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei,
                                  const GLchar* message, const void*) {
  std::fprintf(stderr, "GL debug [type 0x%x, id %u, severity 0x%x]: %s\n", type, id, severity,
               message);
}

}  // namespace

HeadlessContext::~HeadlessContext() {
  // Providers release in their own destructors, while the native context
  // still exists; this only forgets a context that was never unbound.
  if (currentContext() == this) {
    currentContext() = nullptr;
    gl::currentFunctionsSlot() = nullptr;
  }
}

const char* HeadlessContext::providerName() const { return platform::providerName(provider()); }

bool HeadlessContext::makeCurrent() {
  HeadlessContext*& current = currentContext();
  if (current == this) return true;
  if (current != nullptr) current->releaseCurrent();
  if (!bindNative()) return false;
  current = this;
  gl::currentFunctionsSlot() = &functions_;
  return true;
}

void HeadlessContext::releaseCurrent() {
  if (currentContext() != this) return;
  unbindNative();
  currentContext() = nullptr;
  gl::currentFunctionsSlot() = nullptr;
}

bool HeadlessContext::isCurrent() const { return currentContext() == this; }

Status HeadlessContext::finish(Api api, const ContextOptions& options) {
  std::string missing;
#define GLIM_GL_LOAD(type, name, requirement)                                 \
  functions_.name = reinterpret_cast<type>(getProcAddress(#name));            \
  if (functions_.name == nullptr && required(gl::Requirement::requirement, api)) \
    missing += std::string(missing.empty() ? "" : ", ") + #name;
  GLIM_GL_FUNCTIONS(GLIM_GL_LOAD)
#undef GLIM_GL_LOAD
  if (!missing.empty()) return makeError("GL entry points missing: " + missing);
  if (!makeCurrent()) return makeError("cannot make the new context current");

  const auto* versionString = reinterpret_cast<const char*>(functions_.glGetString(GL_VERSION));
  const GlVersion version = parseGlVersion(versionString);
  const std::string got = std::string("got \"") + (versionString ? versionString : "?") + "\"";
  const std::vector<std::string> extensions = currentGlExtensions();
  auto hasExtension = [&](const char* name) {
    return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
  };
  if (api == Api::GL3) {
    if (version.es || version.major * 10 + version.minor < 33)
      return makeError("not a desktop GL 3.3+ context, " + got);
    if (!currentContextIsCoreProfile()) return makeError("not a core profile context, " + got);
  } else if (version.es) {
    if (version.major < 2) return makeError("not an OpenGL ES 2.0+ context, " + got);
  } else if (!hasExtension("GL_ARB_ES2_compatibility")) {
    return makeError("desktop context without GL_ARB_ES2_compatibility cannot run ESSL 1.00, " +
                     got);
  }

  if (options.debug) {
    const int v = version.major * 10 + version.minor;
    const bool coreDebug = version.es ? v >= 32 : v >= 43;
    auto callback = functions_.glDebugMessageCallback;
    if (!coreDebug && hasExtension("GL_KHR_debug") && version.es)
      callback = reinterpret_cast<PFNGLDEBUGMESSAGECALLBACKPROC>(
          getProcAddress("glDebugMessageCallbackKHR"));
    if ((coreDebug || hasExtension("GL_KHR_debug")) && callback != nullptr) {
      functions_.glEnable(GL_DEBUG_OUTPUT);
      functions_.glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
      callback(printDebugMessage, nullptr);
    } else {
      std::fprintf(stderr, "glim: debug context requested, but %s has no KHR_debug\n",
                   providerName());
    }
  }
  // Leave no error behind from the checks above for the caller to trip on.
  while (functions_.glGetError() != GL_NO_ERROR) {
  }
  return {};
}

Result<std::unique_ptr<HeadlessContext>> createHeadlessContext(Api api,
                                                               const ContextOptions& options) {
  const std::string what = std::string("no headless GL context for ") + apiDescription(api);
  if (options.width <= 0 || options.height <= 0)
    return makeError(what + ": invalid size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  if (options.order.empty()) return makeError(what + ": ContextOptions::order lists no provider");

  // Providers bind natively while they set up; start from a thread where no
  // other glim context is bound, as EGL and OSMesa share Mesa's dispatch.
  if (currentContext() != nullptr) currentContext()->releaseCurrent();

  std::string failures;
  for (Provider provider : options.order) {
    auto created = provider == Provider::OSMesa ? detail::createOsMesaContext(api, options)
                                                : detail::createEglContext(provider, api, options);
    std::string why;
    if (created) {
      std::unique_ptr<HeadlessContext> context = std::move(created).value();
      Status finished = context->finish(api, options);
      if (finished) return context;
      why = finished.message();
    } else {
      why = created.message();
    }
    failures += std::string(failures.empty() ? "" : "; ") + providerName(provider) + ": " + why;
  }
  return makeError(what + "; tried " + failures);
}

const HeadlessContext* currentHeadlessContext() { return currentContext(); }

const char* apiName(Api api) { return api == Api::GL3 ? "gl3" : "gles2"; }

const char* providerName(Provider provider) {
  switch (provider) {
    case Provider::EglSurfaceless: return "egl-surfaceless";
    case Provider::EglDevice: return "egl-device";
    case Provider::EglDefaultDisplay: return "egl";
    case Provider::OSMesa: return "osmesa";
  }
  return "?";
}

bool parseProvider(const std::string& name, Provider* out) {
  for (Provider p : {Provider::EglSurfaceless, Provider::EglDevice, Provider::EglDefaultDisplay,
                     Provider::OSMesa}) {
    if (name == providerName(p)) {
      *out = p;
      return true;
    }
  }
  return false;
}

bool parseApi(const std::string& name, Api* out) {
  if (name == "gles2") *out = Api::GLES2;
  else if (name == "gl3") *out = Api::GL3;
  else return false;
  return true;
}

}  // namespace glim::platform
