// toJson / toText for DeviceCaps. JSON keys are the struct's field names, so
// a reader of glim-info --json and of device_caps.h sees one vocabulary.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "platform/device_caps.h"

namespace glim::platform {
namespace {

// Every named extension boolean once, for both formats.
template <class F>
void forEachExtension(const ExtensionSupport& e, F&& f) {
  f("OES_depth_texture", e.OES_depth_texture);
  f("OES_depth24", e.OES_depth24);
  f("OES_packed_depth_stencil", e.OES_packed_depth_stencil);
  f("OES_texture_half_float", e.OES_texture_half_float);
  f("OES_texture_half_float_linear", e.OES_texture_half_float_linear);
  f("OES_texture_float", e.OES_texture_float);
  f("OES_texture_float_linear", e.OES_texture_float_linear);
  f("EXT_color_buffer_half_float", e.EXT_color_buffer_half_float);
  f("EXT_color_buffer_float", e.EXT_color_buffer_float);
  f("OES_standard_derivatives", e.OES_standard_derivatives);
  f("OES_element_index_uint", e.OES_element_index_uint);
  f("EXT_shadow_samplers", e.EXT_shadow_samplers);
  f("OES_rgb8_rgba8", e.OES_rgb8_rgba8);
  f("OES_vertex_array_object", e.OES_vertex_array_object);
  f("EXT_frag_depth", e.EXT_frag_depth);
  f("EXT_texture_rg", e.EXT_texture_rg);
  f("EXT_texture_filter_anisotropic", e.EXT_texture_filter_anisotropic);
  f("EXT_disjoint_timer_query", e.EXT_disjoint_timer_query);
}

template <class F>
void forEachLimit(const DeviceCaps& c, F&& f) {
  f("maxTextureSize", c.maxTextureSize);
  f("maxCubeMapTextureSize", c.maxCubeMapTextureSize);
  f("maxRenderbufferSize", c.maxRenderbufferSize);
  f("maxViewportWidth", c.maxViewportWidth);
  f("maxViewportHeight", c.maxViewportHeight);
  f("maxFragmentTextureUnits", c.maxFragmentTextureUnits);
  f("maxVertexTextureUnits", c.maxVertexTextureUnits);
  f("maxCombinedTextureUnits", c.maxCombinedTextureUnits);
  f("maxVertexAttribs", c.maxVertexAttribs);
  f("maxVaryingVectors", c.maxVaryingVectors);
  f("maxVertexUniformVectors", c.maxVertexUniformVectors);
  f("maxFragmentUniformVectors", c.maxFragmentUniformVectors);
  f("maxSamples", c.maxSamples);
}

}  // namespace

std::string toJson(const DeviceCaps& caps) {
  nlohmann::ordered_json j;
  j["api"] = apiName(caps.api);
  j["es"] = caps.es;
  j["majorVersion"] = caps.majorVersion;
  j["minorVersion"] = caps.minorVersion;
  j["version"] = caps.version;
  j["glslVersion"] = caps.glslVersion;
  j["vendor"] = caps.vendor;
  j["renderer"] = caps.renderer;
  forEachLimit(caps, [&](const char* name, int value) { j[name] = value; });
  j["maxAnisotropy"] = caps.maxAnisotropy;
  j["fragmentHighpFloat"] = caps.fragmentHighpFloat;
  j["fragmentHighpInt"] = caps.fragmentHighpInt;
  j["fragmentHighpFloatBits"] = caps.fragmentHighpFloatBits;
  j["fragmentMediumpFloatBits"] = caps.fragmentMediumpFloatBits;
  j["renderableHalfFloat"] = caps.renderableHalfFloat;
  j["renderableFloat"] = caps.renderableFloat;
  j["renderableDepthTexture"] = caps.renderableDepthTexture;
  j["textureNpot"] = caps.textureNpot;
  nlohmann::ordered_json ext = nlohmann::ordered_json::object();
  forEachExtension(caps.ext, [&](const char* name, bool value) { ext[name] = value; });
  j["ext"] = ext;
  j["extensions"] = caps.extensions;
  return j.dump(2);
}

std::string toText(const DeviceCaps& caps) {
  std::ostringstream out;
  auto line = [&](const char* name, const auto& value) {
    out << std::left << std::setw(32) << name << ' ' << value << '\n';
  };
  auto yesNo = [](bool b) { return b ? "yes" : "no"; };
  line("api", apiName(caps.api));
  line("context", std::string(caps.es ? "OpenGL ES " : "OpenGL ") +
                      std::to_string(caps.majorVersion) + "." +
                      std::to_string(caps.minorVersion));
  line("version", caps.version);
  line("glslVersion", caps.glslVersion);
  line("vendor", caps.vendor);
  line("renderer", caps.renderer);
  forEachLimit(caps, [&](const char* name, int value) { line(name, value); });
  line("maxAnisotropy", caps.maxAnisotropy);
  line("fragmentHighpFloat", yesNo(caps.fragmentHighpFloat));
  line("fragmentHighpInt", yesNo(caps.fragmentHighpInt));
  line("fragmentHighpFloatBits", caps.fragmentHighpFloatBits);
  line("fragmentMediumpFloatBits", caps.fragmentMediumpFloatBits);
  line("renderableHalfFloat", yesNo(caps.renderableHalfFloat));
  line("renderableFloat", yesNo(caps.renderableFloat));
  line("renderableDepthTexture", yesNo(caps.renderableDepthTexture));
  line("textureNpot", yesNo(caps.textureNpot));
  forEachExtension(caps.ext, [&](const char* name, bool value) { line(name, yesNo(value)); });
  line("extensions", caps.extensions.size());
  return out.str();
}

}  // namespace glim::platform
