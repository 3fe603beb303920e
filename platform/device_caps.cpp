// queryDeviceCaps: limits and strings from glGet*, extension support as
// device_caps.h defines it, renderability by probing (feature_probe.h).
#include "platform/device_caps.h"

#include <algorithm>

#include "platform/feature_probe.h"
#include "platform/gl.h"
#include "platform/gl_context_info.h"

namespace glim::platform {
namespace {

int getInt(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

std::string getString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// ES context: the extension string is the whole truth for ES 2.0 code.
void fillFromEsExtensions(DeviceCaps& caps) {
  ExtensionSupport& e = caps.ext;
  auto has = [&](const char* name) { return caps.hasExtension(name); };
  e.OES_depth_texture = has("GL_OES_depth_texture");
  e.OES_depth24 = has("GL_OES_depth24");
  e.OES_packed_depth_stencil = has("GL_OES_packed_depth_stencil");
  e.OES_texture_half_float = has("GL_OES_texture_half_float");
  e.OES_texture_half_float_linear = has("GL_OES_texture_half_float_linear");
  e.OES_texture_float = has("GL_OES_texture_float");
  e.OES_texture_float_linear = has("GL_OES_texture_float_linear");
  e.EXT_color_buffer_half_float = has("GL_EXT_color_buffer_half_float");
  e.EXT_color_buffer_float = has("GL_EXT_color_buffer_float");
  e.OES_standard_derivatives = has("GL_OES_standard_derivatives");
  e.OES_element_index_uint = has("GL_OES_element_index_uint");
  e.EXT_shadow_samplers = has("GL_EXT_shadow_samplers");
  e.OES_rgb8_rgba8 = has("GL_OES_rgb8_rgba8");
  e.OES_vertex_array_object = has("GL_OES_vertex_array_object");
  e.EXT_frag_depth = has("GL_EXT_frag_depth");
  e.EXT_texture_rg = has("GL_EXT_texture_rg");
  e.EXT_texture_filter_anisotropic = has("GL_EXT_texture_filter_anisotropic");
  e.EXT_disjoint_timer_query = has("GL_EXT_disjoint_timer_query");
}

bool hasAnisotropic(const DeviceCaps& caps) {
  return caps.hasExtension("GL_EXT_texture_filter_anisotropic") ||
         caps.hasExtension("GL_ARB_texture_filter_anisotropic") ||
         caps.majorVersion * 10 + caps.minorVersion >= 46;
}

// GL3: everything the booleans name is core in 3.3 except anisotropy.
void fillFromGl3Core(DeviceCaps& caps) {
  ExtensionSupport& e = caps.ext;
  e.OES_depth_texture = e.OES_depth24 = e.OES_packed_depth_stencil = true;
  e.OES_texture_half_float = e.OES_texture_half_float_linear = true;
  e.OES_texture_float = e.OES_texture_float_linear = true;
  e.EXT_color_buffer_half_float = e.EXT_color_buffer_float = true;
  e.OES_standard_derivatives = e.OES_element_index_uint = e.EXT_shadow_samplers = true;
  e.OES_rgb8_rgba8 = e.OES_vertex_array_object = e.EXT_frag_depth = e.EXT_texture_rg = true;
  e.EXT_disjoint_timer_query = true;
  e.EXT_texture_filter_anisotropic = hasAnisotropic(caps);
}

// GLES2 on a desktop context: what ES 2.0 code can use as written.
void fillForEmulatedGles2(DeviceCaps& caps) {
  ExtensionSupport& e = caps.ext;
  // Same enums on desktop GL 2.0+/3.0+ (GL_DEPTH_COMPONENT + GL_UNSIGNED_INT
  // textures, GL_DEPTH_STENCIL, GL_UNSIGNED_INT indices, GL_RGBA8 storage).
  e.OES_depth_texture = e.OES_depth24 = e.OES_packed_depth_stencil = true;
  e.OES_element_index_uint = e.OES_rgb8_rgba8 = true;
  // ESSL 1.00 extensions: only if the compiler takes them in `#version 100`.
  e.OES_standard_derivatives = fragmentShaderCompiles(
      "#version 100\n#extension GL_OES_standard_derivatives : require\n"
      "precision mediump float;\n"
      "void main() { gl_FragColor = vec4(dFdx(gl_FragCoord.x), fwidth(gl_FragCoord.y), 0.0, 1.0); }\n");
  e.EXT_shadow_samplers = fragmentShaderCompiles(
      "#version 100\n#extension GL_EXT_shadow_samplers : require\n"
      "precision mediump float;\nuniform sampler2DShadow shadowMap;\n"
      "void main() { gl_FragColor = vec4(shadow2DEXT(shadowMap, vec3(0.5))); }\n");
  e.EXT_frag_depth = fragmentShaderCompiles(
      "#version 100\n#extension GL_EXT_frag_depth : require\n"
      "precision mediump float;\n"
      "void main() { gl_FragColor = vec4(1.0); gl_FragDepthEXT = 0.5; }\n");
  e.EXT_texture_filter_anisotropic = hasAnisotropic(caps);
  // Left false: half-float / float textures and colour buffers (different
  // enums or 8-bit storage on desktop), EXT_texture_rg (GL_RED_EXT is
  // unsized-only in ES), OES_vertex_array_object and timer queries (the ES
  // entry point names do not exist on desktop).
}

void queryPrecision(DeviceCaps& caps, bool haveQuery) {
  if (caps.es || haveQuery) {
    GLint range[2] = {0, 0};
    GLint precision = 0;
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
    caps.fragmentHighpFloatBits = precision;
    caps.fragmentHighpFloat = precision > 0 && range[1] > 0;
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_INT, range, &precision);
    caps.fragmentHighpInt = range[1] > 0;
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_MEDIUM_FLOAT, range, &precision);
    caps.fragmentMediumpFloatBits = precision;
  }
  if (!caps.es) {
    // Desktop GLSL computes highp everywhere, whatever precision says.
    caps.fragmentHighpFloat = caps.fragmentHighpInt = true;
    if (caps.fragmentHighpFloatBits == 0) caps.fragmentHighpFloatBits = 23;
    if (caps.fragmentMediumpFloatBits == 0) caps.fragmentMediumpFloatBits = 23;
  }
}

}  // namespace

bool DeviceCaps::hasExtension(std::string_view name) const {
  return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
}

DeviceCaps queryDeviceCaps() {
  DeviceCaps caps;
  const HeadlessContext* context = currentHeadlessContext();
  if (context == nullptr) return caps;
  while (glGetError() != GL_NO_ERROR) {
  }

  caps.api = context->api();
  const GlVersion version = currentGlVersion();
  caps.es = version.es;
  caps.majorVersion = version.major;
  caps.minorVersion = version.minor;
  caps.glslVersion = getString(GL_SHADING_LANGUAGE_VERSION);
  caps.vendor = getString(GL_VENDOR);
  caps.renderer = getString(GL_RENDERER);
  caps.version = getString(GL_VERSION);
  caps.extensions = currentGlExtensions();
  const bool es2Compatible = caps.es || caps.hasExtension("GL_ARB_ES2_compatibility") ||
                             caps.majorVersion * 10 + caps.minorVersion >= 41;

  caps.maxTextureSize = getInt(GL_MAX_TEXTURE_SIZE);
  caps.maxCubeMapTextureSize = getInt(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
  caps.maxRenderbufferSize = getInt(GL_MAX_RENDERBUFFER_SIZE);
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  caps.maxViewportWidth = viewport[0];
  caps.maxViewportHeight = viewport[1];
  caps.maxFragmentTextureUnits = getInt(GL_MAX_TEXTURE_IMAGE_UNITS);
  caps.maxVertexTextureUnits = getInt(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS);
  caps.maxCombinedTextureUnits = getInt(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  caps.maxVertexAttribs = getInt(GL_MAX_VERTEX_ATTRIBS);
  if (es2Compatible) {
    caps.maxVaryingVectors = getInt(GL_MAX_VARYING_VECTORS);
    caps.maxVertexUniformVectors = getInt(GL_MAX_VERTEX_UNIFORM_VECTORS);
    caps.maxFragmentUniformVectors = getInt(GL_MAX_FRAGMENT_UNIFORM_VECTORS);
  } else {
    caps.maxVaryingVectors = getInt(GL_MAX_VARYING_COMPONENTS) / 4;
    caps.maxVertexUniformVectors = getInt(GL_MAX_VERTEX_UNIFORM_COMPONENTS) / 4;
    caps.maxFragmentUniformVectors = getInt(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS) / 4;
  }
  // Multisampled FBOs are GL3 API (ES 2.0 has none).
  caps.maxSamples = caps.api == Api::GL3 ? getInt(GL_MAX_SAMPLES) : 0;

  queryPrecision(caps, es2Compatible);

  if (caps.es) fillFromEsExtensions(caps);
  else if (caps.api == Api::GL3) fillFromGl3Core(caps);
  else fillForEmulatedGles2(caps);

  caps.textureNpot = caps.api == Api::GL3 || caps.hasExtension("GL_OES_texture_npot");

  if (caps.ext.EXT_texture_filter_anisotropic) {
    GLfloat anisotropy = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &anisotropy);
    caps.maxAnisotropy = anisotropy;
  }

  // The probes use the formats this API's code would use; where the texture
  // kind itself is missing, there is nothing to render to.
  caps.renderableHalfFloat = caps.ext.OES_texture_half_float &&
                             colorTextureIsRenderable(halfFloatColorFormat(caps.api));
  caps.renderableFloat =
      caps.ext.OES_texture_float && colorTextureIsRenderable(floatColorFormat(caps.api));
  caps.renderableDepthTexture =
      caps.ext.OES_depth_texture && depthTextureIsRenderable(depthTextureFormat(caps.api));

  while (glGetError() != GL_NO_ERROR) {
  }
  return caps;
}

}  // namespace glim::platform
