#include "runtime/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/gfx/commands.h"
#include "runtime/gfx/state_cache.h"
#include "runtime/gfx/texture.h"
#include "runtime/gfx/timer.h"
#include "runtime/math/probe_sampling.h"
#include "runtime/render/draw_key.h"
#include "runtime/render/exposure.h"
#include "runtime/render/material_binding.h"
#include "runtime/render/pass_states.h"
#include "runtime/render/scene.h"
#include "runtime/render/shadow_pass.h"

namespace glim::render {

using gfx::ShaderKey;

namespace {

glm::mat4 toMat4(const std::array<float, 16>& m) { return glm::make_mat4(m.data()); }

}  // namespace

// ---------------------------------------------------------------------------

CameraView cameraView(const format::Camera& camera, float viewportAspect) {
  CameraView v;
  glm::mat4 world = toMat4(camera.transform);
  v.view = glm::inverse(world);
  v.position = glm::vec3(world[3]);
  v.forward = glm::normalize(-glm::vec3(world[2]));
  float aspect = camera.aspect > 0.0f ? camera.aspect : viewportAspect;
  float znear = camera.znear > 0.0f ? camera.znear : 0.1f;
  if (camera.projection == format::CameraProjection::Orthographic) {
    float far = camera.zfar > znear ? camera.zfar : 1000.0f;
    v.proj = glm::ortho(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, znear, far);
  } else if (camera.zfar > znear) {
    v.proj = glm::perspective(camera.yfov, aspect, znear, camera.zfar);
  } else {
    v.proj = glm::infinitePerspective(camera.yfov, aspect, znear);
  }
  return v;
}

CameraView defaultCameraView(const format::Level& level, float viewportAspect) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const format::Instance& inst : level.instances) {
    if (inst.mesh >= level.meshes.size()) continue;
    const format::Mesh& m = level.meshes[inst.mesh];
    glm::vec3 a, b;
    worldBounds(toMat4(inst.transform), glm::make_vec3(m.boundsMin.data()), glm::make_vec3(m.boundsMax.data()), a, b);
    lo = glm::min(lo, a);
    hi = glm::max(hi, b);
  }
  if (!(lo.x <= hi.x)) lo = glm::vec3(-1.0f), hi = glm::vec3(1.0f);
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = std::max(0.5f * glm::length(hi - lo), 0.1f);
  CameraView v;
  v.position = centre + glm::normalize(glm::vec3(0.6f, 0.5f, 0.8f)) * radius * 1.6f;
  v.forward = glm::normalize(centre - v.position);
  v.view = glm::lookAt(v.position, centre, glm::vec3(0.0f, 1.0f, 0.0f));
  v.proj = glm::perspective(0.8f, viewportAspect, radius * 0.01f, radius * 5.0f);
  return v;
}

Result<CameraView> findCameraView(const format::Level& level, const std::string& name, float viewportAspect) {
  if (name.empty()) {
    if (level.cameras.empty()) return defaultCameraView(level, viewportAspect);
    return cameraView(level.cameras.front(), viewportAspect);
  }
  std::string names;
  for (const format::Camera& c : level.cameras) {
    if (c.name == name) return cameraView(c, viewportAspect);
    names += (names.empty() ? "" : ", ") + c.name;
  }
  return makeError("no camera named \"" + name + "\" (the level has: " + (names.empty() ? "none" : names) + ")");
}

// ---------------------------------------------------------------------------

struct Renderer::Impl {
  RenderSettings settings;
  gfx::ProgramCache programs{gfx::FeatureLevel::Gles2, {}};
  Scene scene;
  ShadowMap shadowMap;
  ShadowProjection shadow;
  float shadowDistance = 40.0f;
  gfx::StateCache cache;
  gfx::GpuTimer timer;
  PassObserver observer;

  Status drawSky(const CameraView& camera);
  Status drawSurfaces(const CameraView& camera, bool dynamicShadow, FrameStats& stats);
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

size_t Renderer::instanceCount() const { return impl_->scene.instances.size(); }
const RenderSettings& Renderer::settings() const { return impl_->settings; }
const gfx::ProgramCache& Renderer::programs() const { return impl_->programs; }
const ShadowProjection& Renderer::shadowProjection() const { return impl_->shadow; }
void Renderer::setPassObserver(PassObserver observer) { impl_->observer = std::move(observer); }

Status Renderer::setInstanceTransform(size_t instance, const glm::mat4& transform) {
  Scene& scene = impl_->scene;
  if (instance >= scene.instances.size())
    return makeError("setInstanceTransform: instance " + std::to_string(instance) + " out of range (the level has " +
                     std::to_string(scene.instances.size()) + ")");
  SceneInstance& s = scene.instances[instance];
  s.transform = transform;
  s.normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  const GpuMesh& mesh = scene.meshes[s.mesh];
  worldBounds(transform, mesh.boundsMin, mesh.boundsMax, s.worldMin, s.worldMax);
  s.probeCached = false;
  return {};
}

std::vector<std::string> Renderer::permutationReport() const {
  std::vector<std::string> lines;
  for (const auto& [id, prog] : impl_->programs.programs())
    lines.push_back(prog->entries() + " [" + gfx::describeKey(prog->key()) + "]: " +
                    std::to_string(prog->samplerCount()) + " samplers");
  return lines;
}

Result<std::unique_ptr<Renderer>> Renderer::create(const format::Level& level, const RenderSettings& settings) {
  std::unique_ptr<Renderer> r(new Renderer());
  Impl& d = *r->impl_;
  d.settings = settings;
  gfx::ShaderOptions options;
  options.fragmentHighp = settings.level == gfx::FeatureLevel::Gl3 || settings.caps.fragmentHighpFloat;
  d.programs = gfx::ProgramCache(settings.level, options);
  // Errors raised before the upload are the caller's, not the level's.
  (void)gfx::takeGlErrors();
  auto scene = uploadScene(level, settings);
  if (!scene) return scene.error();
  d.scene = std::move(*scene);
  auto map = createShadowMap(settings.tier, d.scene.sun, settings.level, settings.caps);
  if (!map) return map.error();
  d.shadowMap = std::move(*map);
  d.timer = gfx::GpuTimer(settings.level, settings.caps);
  if (std::string errors = gfx::takeGlErrors(); !errors.empty())
    return makeError("creating the dynamic shadow map and timer raised GL error " + errors);
  d.shadowDistance = settings.shadowDistance > 0.0f ? settings.shadowDistance : d.scene.dynamicShadowDistance;
  if (!(settings.exposure > 0.0f))
    d.settings.exposure = autoExposure(d.scene.sun, d.scene.sunRadiance, d.scene.env.skyIrradianceLuma,
                                       d.scene.lumaMax);
  return r;
}

Status Renderer::Impl::drawSky(const CameraView& camera) {
  auto prog = programs.get(gfx::ProgramKind::Sky, ShaderKey{gfx::kKeyEnvironment});
  if (!prog) return prog.error();
  const gfx::Program& p = **prog;
  const gfx::UniformLocations& u = p.locations();
  cache.apply(kFullscreenState);
  cache.useProgram(p.name());
  // World-space view ray = forward + x right / P00 + y up / P11 (perspective); an
  // orthographic camera sees the sky along its forward axis.
  glm::mat3 camToWorld = glm::inverse(glm::mat3(camera.view));
  const bool ortho = camera.proj[3][3] == 1.0f;
  glm::vec3 right = ortho ? glm::vec3(0.0f) : camToWorld[0] / camera.proj[0][0];
  glm::vec3 up = ortho ? glm::vec3(0.0f) : camToWorld[1] / camera.proj[1][1];
  glm::vec3 forward = -camToWorld[2];
  if (!ortho) forward += camToWorld[0] * (camera.proj[2][0] / camera.proj[0][0]) +
                         camToWorld[1] * (camera.proj[2][1] / camera.proj[1][1]);
  gfx::setUniform(u.skyForward, forward);
  gfx::setUniform(u.skyRight, right);
  gfx::setUniform(u.skyUp, up);
  const EnvironmentInfo& e = scene.env;
  gfx::setUniform(u.envInfo, glm::vec4(e.size, e.levelCount, e.rgbmRange, e.skyIrradianceLuma));
  gfx::setUniform(u.exposure, settings.exposure);
  cache.bindTexture(p.units().environment, scene.environment.get());
  scene.fullscreen.draw();
  return {};
}

Status Renderer::Impl::drawSurfaces(const CameraView& camera, bool dyn, FrameStats& stats) {
  const glm::mat4 viewProj = camera.proj * camera.view;
  const bool haveLightmap = !scene.lightmap0.empty();
  const bool haveProbes = !scene.probeGrids.empty();
  const bool esm = settings.tier.tier == quality::ShadowTier::StaticEsm;
  const int budget = gfx::fragmentSamplerBudget(settings.level);

  struct Draw {
    size_t instance, prim;
    float distance;
    bool blend;
  };
  std::vector<Draw> drawList;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const SceneInstance& s = scene.instances[i];
    glm::vec3 nearest = glm::clamp(camera.position, s.worldMin, s.worldMax);
    float dist = glm::length(nearest - camera.position);
    const GpuMesh& mesh = scene.meshes[s.mesh];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const format::Material* m = scene.materialOf(s, pi);
      drawList.push_back({i, pi, dist, m && m->alphaMode == format::AlphaMode::Blend});
    }
  }
  // Opaque front to back, then blended back to front.
  std::stable_sort(drawList.begin(), drawList.end(), [](const Draw& a, const Draw& b) {
    if (a.blend != b.blend) return !a.blend;
    return a.blend ? a.distance > b.distance : a.distance < b.distance;
  });

  bool observedOpaque = false;
  for (const Draw& dr : drawList) {
    SceneInstance& s = scene.instances[dr.instance];
    const GpuPrimitive& gp = scene.meshes[s.mesh].primitives[dr.prim];
    const format::Material* m = scene.materialOf(s, dr.prim);

    DrawInputs in;
    in.materialBits = materialKeyBits(m, scene.textures.size());
    in.lightmapped = s.lighting == format::InstanceLighting::Lightmapped && haveLightmap &&
                     s.lightmapPage < scene.lightmap0.size() && (gp.flags & format::kPrimHasUv1);
    in.probes = haveProbes;
    in.sun = scene.sun;
    in.dfShadow = scene.dfShadow;
    in.dynamicShadow = dyn;
    in.withinShadowDistance = dr.distance < shadowDistance;
    in.esm = esm;
    in.packedShadow = shadowMap.packed;
    in.environment = bool(scene.environment);
    in.tangents = (gp.flags & format::kPrimHasTangents) != 0;
    in.skinLut = settings.skinLut && bool(scene.skinLut);
    in.samplerBudget = budget;
    const ShaderKey key = drawKey(in);
    if (staticOnlyDraw(in)) ++stats.staticOnlyDraws;

    auto prog = programs.get(gfx::ProgramKind::Mesh, key);
    if (!prog) return prog.error();
    const gfx::Program& p = **prog;
    const gfx::UniformLocations& u = p.locations();
    const gfx::SamplerUnits& units = p.units();

    if (dr.blend && !observedOpaque) {
      if (observer) observer("opaque surfaces", cache);
      observedOpaque = true;
    }
    gfx::PipelineState state = dr.blend ? kBlendState : kOpaqueState;
    state.cullFace = !(m && (m->flags & format::kMatDoubleSided));
    state.frontFace = glm::determinant(glm::mat3(s.transform)) < 0.0f ? GL_CW : GL_CCW;
    cache.apply(state);
    cache.useProgram(p.name());

    gfx::setUniform(u.viewProj, viewProj);
    gfx::setUniform(u.model, s.transform);
    gfx::setUniform(u.normalMatrix, s.normalMatrix);
    gfx::setUniform(u.posOrigin, gp.posOrigin);
    gfx::setUniform(u.posExtent, gp.posExtent);
    gfx::setUniform(u.uv0Xform, gp.uv0Xform);
    gfx::setUniform(u.cameraPos, camera.position);
    gfx::setUniform(u.exposure, settings.exposure);
    bindMaterial(p, m, scene, cache);

    if (key.has(gfx::kKeyLightmap)) {
      const glm::vec4& so = s.lightmapScaleOffset;
      gfx::setUniform(u.uv1Xform, glm::vec4(gp.uv1Extent.x * so[0], gp.uv1Extent.y * so[1],
                                            gp.uv1Origin.x * so[0] + so[2], gp.uv1Origin.y * so[1] + so[3]));
      cache.bindTexture(units.lightmap0, scene.lightmap0[s.lightmapPage].get());
      cache.bindTexture(units.lightmap1, scene.lightmap1[s.lightmapPage].get());
      gfx::setUniform(u.lumaMax, scene.lumaMax);
    }
    if (key.has(gfx::kKeyProbe)) {
      // Probe SH at the object's centre, on the CPU (static probe-lit objects: once).
      if (!s.probeCached || s.lighting == format::InstanceLighting::Dynamic) {
        s.probe = math::sampleProbes(scene.probeGrids, 0.5f * (s.worldMin + s.worldMax));
        s.probeCached = true;
      }
      for (int ch = 0; ch < 3; ++ch)
        gfx::setUniform(u.probeSh[ch], glm::vec4(s.probe.sh.c[0][ch], s.probe.sh.c[1][ch], s.probe.sh.c[2][ch],
                                                 s.probe.sh.c[3][ch]));
      gfx::setUniform(u.probeShadow, s.probe.shadow);
    }
    if (key.has(gfx::kKeySun)) {
      gfx::setUniform(u.sunDir, scene.sunToLight);
      gfx::setUniform(u.sunRadiance, scene.sunRadiance);
      gfx::setUniform(u.dfSoftness, settings.dfSoftness);
    }
    if (key.has(gfx::kKeyShadowEsm) || key.has(gfx::kKeyShadowHard)) {
      gfx::setUniform(u.shadowMatrix, shadow.shadowMatrix);
      // Depth bias: a slope allowance of a few texels, in depth units.
      const float bias = settings.shadowBiasTexels * shadow.texelWorld / shadow.depthRange;
      // Receivers look the map up from a point pushed along their normal by a texel or so,
      // which removes acne at grazing sun angles without a large constant bias (normal offset).
      gfx::setUniform(u.shadowNormalOffset, settings.shadowBiasTexels * shadow.texelWorld);
      gfx::setUniform(u.shadowParams, glm::vec4(settings.tier.esmExponent, bias, 0.8f * shadowDistance, shadowDistance));
      gfx::setUniform(u.shadowTexel, glm::vec4(1.0f / float(shadowMap.size), float(shadowMap.size), 0.0f, 0.0f));
      cache.bindTexture(units.shadowMap, shadowMap.texture[0].get());
    }
    if (key.has(gfx::kKeyEnvironment)) {
      const EnvironmentInfo& e = scene.env;
      gfx::setUniform(u.envInfo, glm::vec4(e.size, e.levelCount, e.rgbmRange, e.skyIrradianceLuma));
      gfx::setUniformArray(u.envRoughness, e.roughness, 8);
      cache.bindTexture(units.environment, scene.environment.get());
    }
    if (key.has(gfx::kKeySkinLut)) cache.bindTexture(units.skinLut, scene.skinLut.get());

    gp.geometry.draw();
    ++stats.draws;
  }
  if (observer) observer(observedOpaque ? "blended surfaces" : "opaque surfaces", cache);
  return {};
}

Result<FrameStats> Renderer::renderFrame(const CameraView& camera, int width, int height, GLuint framebuffer) {
  Impl& d = *impl_;
  FrameStats stats;
  auto t0 = std::chrono::steady_clock::now();
  // The caller may have changed GL state since the last frame.
  d.cache.invalidate();
  d.timer.begin();

  const bool dyn = d.shadowMap.size > 0;
  if (dyn) {
    d.shadow = computeShadowProjection(-d.scene.sunToLight, camera.position, d.shadowDistance, d.shadowMap.size,
                                       d.scene.levelMin, d.scene.levelMax);
    if (Status s = renderShadowMap(d.shadowMap, d.shadow, d.scene, d.programs, d.cache, stats.shadowDraws,
                                   d.observer);
        !s)
      return s.error();
  }

  d.cache.bindFramebuffer(framebuffer);
  d.cache.viewport(0, 0, width, height);
  d.cache.apply(kFullscreenState);  // depth writes on for the clear
  gfx::clearColorDepth(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (d.scene.environment) {
    if (Status s = d.drawSky(camera); !s) return s.error();
    if (d.observer) d.observer("sky", d.cache);
  }
  if (Status s = d.drawSurfaces(camera, dyn, stats); !s) return s.error();

  d.cache.apply(kEndOfFrameState);
  d.cache.useProgram(0);
  d.cache.activeUnit(0);
  if (d.observer) d.observer("end of frame", d.cache);

  auto t1 = std::chrono::steady_clock::now();
  stats.cpuMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (d.timer.available())
    stats.gpuMs = d.timer.end();
  else
    gfx::finish();
  if (std::string errors = gfx::takeGlErrors(); !errors.empty())
    return makeError("frame raised GL error " + errors);
  return stats;
}

// ---------------------------------------------------------------------------

Result<OffscreenTarget> OffscreenTarget::create(int width, int height, const platform::DeviceCaps& caps) {
  if (width <= 0 || height <= 0 || width > caps.maxRenderbufferSize || height > caps.maxRenderbufferSize)
    return makeError("render target " + std::to_string(width) + "x" + std::to_string(height) +
                     " outside 1.." + std::to_string(caps.maxRenderbufferSize));
  OffscreenTarget t;
  t.width_ = width;
  t.height_ = height;
  const gfx::FeatureLevel level = caps.api == platform::Api::GL3 ? gfx::FeatureLevel::Gl3 : gfx::FeatureLevel::Gles2;
  gfx::TextureDesc desc;
  desc.width = width;
  desc.height = height;
  desc.filter = gfx::Filter::Nearest;
  t.color_ = gfx::createTexture(level, desc);
  t.depth_ = gfx::createDepthRenderbuffer(width, height, caps.ext.OES_depth24);
  gfx::FramebufferDesc fb;
  fb.color = t.color_.get();
  fb.depthBuffer = t.depth_.get();
  auto fbo = gfx::createFramebuffer(level, fb, "RGBA8 + depth render target");
  if (!fbo) return fbo.error();
  t.framebuffer_ = std::move(*fbo);
  return t;
}

std::vector<uint8_t> OffscreenTarget::readPixels() const {
  std::vector<uint8_t> rows = gfx::readPixelsRgba8(framebuffer_.get(), width_, height_);
  std::vector<uint8_t> out(rows.size());
  const size_t stride = size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out[size_t(height_ - 1 - y) * stride], &rows[size_t(y) * stride], stride);
  return out;
}

}  // namespace glim::render
