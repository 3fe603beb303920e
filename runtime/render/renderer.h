// The forward renderer (docs/renderer.md): uploads a validated format::Level once
// and draws it — lightmapped statics (SH luma + chroma, DF static
// shadow), probe-lit dynamic objects and statics without lightmap UVs (probe SH
// + shadow as uniforms, interpolated on the CPU), the sun's direct light with
// GGX, sky specular from the prefiltered environment, one dynamic shadow map
// around the camera (ESM or hard, by tier), filmic tone map at output.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "platform/device_caps.h"
#include "platform/result.h"
#include "runtime/format/level.h"
#include "runtime/gfx/feature_level.h"
#include "runtime/gfx/program.h"
#include "runtime/gfx/state_cache.h"
#include "runtime/quality/shadow_tier.h"

namespace glim::render {

struct RenderSettings {
  gfx::FeatureLevel level = gfx::FeatureLevel::Gles2;
  platform::DeviceCaps caps;     // of the context, clamped to the device profile
  quality::TierChoice tier;      // shadow tier, storage, exponent, map size
  float exposure = 0.0f;         // multiplies linear radiance before the tone curve; 0 = auto (see renderer.cpp)
  float dfSoftness = 0.08f;      // static shadow smoothstep half-width, DF units
  float shadowDistance = 0.0f;   // dynamic shadow radius around the camera (m); 0 = the level's (30–60 m)
  float shadowBiasTexels = 1.5f; // receiver depth bias, in shadow-map texels of slope
  bool skinLut = false;          // skin from the LUT texture where the budget allows (comparison path)
};

struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
};

// A level camera at the viewport's aspect (the camera's own aspect when it has one).
CameraView cameraView(const format::Camera& camera, float viewportAspect);
// Looks at the level's bounds from above and to the side, when it has no camera.
CameraView defaultCameraView(const format::Level& level, float viewportAspect);
// The camera named `name` ("" = the first one, else the default view); error lists the names.
Result<CameraView> findCameraView(const format::Level& level, const std::string& name, float viewportAspect);

struct FrameStats {
  double cpuMs = 0.0;    // submitting the frame (culling, uniforms, draw calls)
  double gpuMs = -1.0;   // GPU time from a timer query, -1 where the device has none
  int draws = 0;         // main-pass draw calls
  int shadowDraws = 0;   // caster draw calls into the dynamic shadow map
  int staticOnlyDraws = 0;  // draws beyond the dynamic shadow distance (static-only permutation)
};

// The dynamic shadow map's projection for a camera position: an orthographic box
// along the sun, `radius` metres around the camera, its centre snapped to whole
// shadow texels in light space so static shadow edges do not crawl as the camera
// moves; depth spans the level's bounds.
struct ShadowProjection {
  glm::mat4 lightViewProj{1.0f};  // world -> clip
  glm::mat4 shadowMatrix{1.0f};   // world -> [0,1]^3 (uv, depth)
  float texelWorld = 0.0f;        // metres per shadow texel
  float depthRange = 1.0f;        // metres covered by depth 0..1
};
ShadowProjection computeShadowProjection(const glm::vec3& sunDirection, const glm::vec3& cameraPosition, float radius,
                                         int mapSize, const glm::vec3& levelMin, const glm::vec3& levelMax);

// Called after each pass of a frame ("shadow casters", "esm blur", "sky",
// "opaque surfaces", "blended surfaces", "end of frame") with the state cache as
// the pass left it: what tests compare with the GL state.
using PassObserver = std::function<void(std::string_view pass, const gfx::StateCache& cache)>;

class Renderer {
 public:
  // Uploads everything; the context that will draw must be current.
  static Result<std::unique_ptr<Renderer>> create(const format::Level& level, const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame into `framebuffer` (0 = the context's own) of width × height.
  Result<FrameStats> renderFrame(const CameraView& camera, int width, int height, GLuint framebuffer);

  // Moves an instance (dynamic objects): transform is object -> world. An index
  // past instanceCount() is an error naming both.
  Status setInstanceTransform(size_t instance, const glm::mat4& transform);
  size_t instanceCount() const;

  const RenderSettings& settings() const;
  const gfx::ProgramCache& programs() const;
  // Human-readable lines: which permutations were compiled and their sampler counts.
  std::vector<std::string> permutationReport() const;
  // The last frame's shadow projection (identity when the tier has no dynamic shadow).
  const ShadowProjection& shadowProjection() const;
  // Sees every pass of the following frames (tests; empty: none).
  void setPassObserver(PassObserver observer);

 private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An offscreen RGBA8 colour + depth target and its read-back.
class OffscreenTarget {
 public:
  static Result<OffscreenTarget> create(int width, int height, const platform::DeviceCaps& caps);
  GLuint framebuffer() const { return framebuffer_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8 pixels, rows top-down (as image files store them).
  std::vector<uint8_t> readPixels() const;

 private:
  gfx::Framebuffer framebuffer_;
  gfx::Texture color_;
  gfx::Renderbuffer depth_;
  int width_ = 0, height_ = 0;
};

}  // namespace glim::render
