// RadianceCapture: given points (position + normal), the incoming radiance at
// each as L1 SH RGB, by capturing an N×N-per-face cube map around it. What a ray
// sees is the caller's business (a RadianceFn: sky on a miss, the current pass's
// outgoing radiance on a hit), so one backend serves every radiosity pass and the
// probes. Backends: rays through Embree (embree_capture.h), and cube maps rendered with GL
// (gl_radiance_capture.h), which cannot call a RadianceFn from its shaders: it renders what the
// caller last gave setSurfaceRadiance (surface_radiance.h) and ignores the function
// (docs/bake.md "GL raster capture").
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/cube_sh.h"
#include "platform/result.h"
#include "runtime/math/sh.h"

namespace glim::cook {

struct CapturePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit; directions below it carry no light
  bool fullSphere = false;             // probes: capture every direction
  // Seeds this point's jittered directions; kIndexKey = its index in the capture call. A
  // caller that captures the same point in different batches gives it a stable key, so its
  // result does not depend on which batch it was in.
  static constexpr uint64_t kIndexKey = ~uint64_t(0);
  uint64_t sampleKey = kIndexKey;
};

struct SurfaceHit {
  enum class Kind : uint8_t { Miss, Mesh, ShapeLight };
  Kind kind = Kind::Miss;
  int instance = -1;        // Scene::instances index (Kind::Mesh)
  int primitive = -1;       // primitive within the instance's mesh
  uint32_t triangle = 0;    // triangle within the primitive
  glm::vec2 barycentric{0.0f};  // (u, v) of vertices 1 and 2
  int shapeLight = -1;      // Scene::shapeLights index (Kind::ShapeLight)
  float distance = 0.0f;
  bool backFace = false;    // the ray hit the side opposite the geometric normal
  glm::vec3 position{0.0f};
  glm::vec3 geometricNormal{0.0f};  // world space, unit, facing the winding's front
};

// Radiance arriving along -direction from what the ray hit (or the sky on a miss).
// Called concurrently from several threads: it must not mutate shared state.
using RadianceFn = std::function<glm::vec3(const SurfaceHit& hit, const glm::vec3& direction)>;

// How a point's directions are chosen (docs/bake.md "Capture").
enum class CaptureSampler : uint8_t {
  // One ray per texel of an N×N-per-face cube map (the cube-map capture of docs/bake.md), weighted by
  // Y_i × the texel's solid angle; `jitter` moves each ray to a seeded spot in its texel.
  Cube,
  // Stratified hemisphere about the point's normal, importance-sampled for L1 irradiance:
  // pdf p(ω) = (1/4 + cosθ/2)/π (half uniform, half cosine), the kernel of the SH-L1
  // irradiance E(n) = ∫ L(ω)(1/4 + cosθ/2) dω. Each ray weighs Y_i(ω)/(M·p(ω)) — bounded
  // (≤ 4π·Y_i/M), unbiased for the 4 coefficients, and every ray of an unoccluded uniform sky
  // contributes exactly π·L/M to E. R×3R strata in (CDF of cosθ, φ), one seeded random
  // sample in each; points with fullSphere use the cube.
  Hemisphere,
};

struct CaptureOptions {
  int cubeResolution = 32;   // N: texels per cube face edge
  bool jitter = false;       // stratified: one ray at a seeded random spot inside each cube texel
  CaptureSampler sampler = CaptureSampler::Cube;
  // Cube sampler, points without fullSphere: how each point's cube is turned (cube_sh.h). Probes
  // (fullSphere) always use the world's axes.
  CubeFrame cubeFrame = CubeFrame::World;
  int hemisphereSamples = 0;  // Hemisphere: rays per point, rounded to 3R²; 0 = 3N² (the cube's hemisphere)
  // Every hit carries no light (a sky-only pass with no emissive geometry or shape light):
  // trace occlusion rays (any hit, rtcOccluded16) and call the radiance function for misses
  // only. Same result as a full trace; backFaceFraction is not measured (0).
  bool occlusionOnly = false;
  // Adaptive ray count (Hemisphere sampler, points without fullSphere; docs/bake.md "Adaptive
  // rays"): trace a first batch of one ray per 2×2 block of strata (the sub-stratum picked by a
  // seeded hash, the ray weighted by the block's stratum count: itself a stratified, unbiased
  // estimator with a quarter of the rays) and stop there when the batch is unanimous — every
  // ray's radiance equal to the others' within `adaptiveTolerance` times the largest channel
  // value of the batch (all sky, all geometry). Otherwise trace the other strata and return the
  // full estimator over all of them, bit-identical to a capture without the option. Off = the
  // full estimator everywhere.
  bool adaptiveRays = false;
  float adaptiveTolerance = 0.01f;
  uint32_t seed = 1;
  int threads = 0;           // 0 = all cores
  float normalOffset = 1e-3f;  // ray origins move this far (metres) along the normal
  // Called now and then from one worker thread with (points done, points in all).
  std::function<void(size_t, size_t)> progress;
};

struct CaptureStats {
  uint64_t rays = 0;
  uint64_t earlyStops = 0;  // adaptiveRays: points that stopped after the first batch
  uint64_t backFaceHits = 0;
  double seconds = 0.0;
};

struct CaptureResult {
  std::vector<math::Sh1Rgb> sh;          // one per point
  std::vector<float> backFaceFraction;   // share of traced rays that hit a back face
  std::vector<uint8_t> stoppedEarly;     // adaptiveRays: 1 where the point stopped after the first batch
  CaptureStats stats;
};

// A segment test for direct light: is anything between origin and origin + direction·maxDistance?
struct ShadowRay {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit
  float maxDistance = 1e30f;
};

// A ray for RadianceCapture::radianceAlong.
struct TraceRay {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit
  // Back faces of this Scene::instances index are passed through: a ray from inside a closed
  // object (a metal's environment capture at its centre) sees out of it; its front faces stay.
  int skipInstance = -1;
};

struct SurfaceRadiance;  // surface_radiance.h

class RadianceCapture {
 public:
  virtual ~RadianceCapture() = default;
  // True for a backend that renders the scene: its capture() shows what the last
  // setSurfaceRadiance gave, not what `radiance` would return; the caller must hand it the same
  // light as data before every capture whose radiance function changes.
  virtual bool rendersSurfaces() const { return false; }
  virtual Status setSurfaceRadiance(const SurfaceRadiance& data) const {
    (void)data;
    return {};
  }
  virtual CaptureResult capture(const std::vector<CapturePoint>& points, const RadianceFn& radiance,
                                const CaptureOptions& options) const = 0;
  // One byte per ray: 1 = blocked. Shape lights never block (they are emitters, not geometry).
  virtual std::vector<uint8_t> occluded(const std::vector<ShadowRay>& rays, int threads) const = 0;
  // The radiance arriving along each ray: radiance(first hit, direction), or radiance(miss,
  // direction); one value per ray, the same for any thread count. The metals' environment
  // captures use it (cooker/radiosity/metal_environment.h). A backend that cannot trace single
  // rays returns an empty vector (the bake then notes that metals reflect nothing).
  virtual std::vector<glm::vec3> radianceAlong(const std::vector<TraceRay>& rays, const RadianceFn& radiance,
                                               int threads) const {
    (void)rays;
    (void)radiance;
    (void)threads;
    return {};
  }
};

}  // namespace glim::cook
