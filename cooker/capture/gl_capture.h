// The GL raster capture backend (docs/bake.md "Capture", "GL raster capture"): for a batch of
// points it renders the static scene into the six faces of an N×N-per-face cube around each
// point, many points per framebuffer (an atlas of faces), and projects every cube to L1 SH on
// the GPU: a reduction in float render targets multiplies each face texel by Y_i × its solid
// angle (the weights of cube_sh.h, the same directions and weights as the Embree capture's
// Cube sampler) and sums per point; only the sums are read back (4 RGBA floats per point: the
// 12 SH values and two counts), never a face.
//
// What a surface sends back is data the GPU reads, not the CPU callback of RadianceCapture
// (a RadianceFn cannot run in a shader): a GlRadianceScene (surface_radiance.h) — the previous
// pass's outgoing radiance as lightmap pages and per vertex, emissive colour per material, shape
// lights, a sky. GlRadianceCapture (gl_radiance_capture.h) puts it behind RadianceCapture for the
// bake's `--capture gl`.
//
// Needs a GL 3.3 core context (Api::GL3: RGBA32F render targets, several colour attachments,
// texelFetch); it makes its own headless context (platform/context.h) and refuses clearly where
// none can be made or its float targets are not renderable. Deterministic on a given driver:
// every sum is a fixed loop inside one fragment, no blending, no atomics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/radiance_capture.h"
#include "cooker/capture/surface_radiance.h"
#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

// What surfaces and the sky send: the radiosity's per-pass data (surface_radiance.h).
using GlRadiancePage = SurfaceRadiancePage;
using GlRadianceScene = SurfaceRadiance;

struct GlCaptureSetup {
  bool includeDynamic = false;  // as EmbreeSceneOptions: dynamic objects are invisible to the bake
  int maxPointsPerBatch = 512;  // points rendered into one atlas before its reduction
  // Near plane of each face's projection as a fraction of CaptureOptions::normalOffset (the eye
  // already sits normalOffset above the surface, like the Embree rays' origins, which start at
  // t = 0). Depth is the linear distance (gl_FragDepth = |p − eye| / far), so this does not
  // cost depth precision; it only drops what is closer than 1 % of the offset.
  float nearFraction = 0.01f;
  // Per face, draw only the triangles that can cover one of its kept texels: skip those wholly
  // outside its frustum, behind the eye or below a hemisphere point's surface, and scissor the face
  // to the texels above the horizon (the same pixels either way; tested). (The name is from the
  // first version, which culled clusters of 32 consecutive triangles.)
  bool cullClusters = true;
  // Segments around a sphere shape light's equator (rings: half as many). The tessellation's
  // vertices lie slightly outside the sphere so that its silhouette's area equals the disc's
  // (gl_capture.cpp); the ray-traced sphere and this mesh then disagree only on texels whose
  // centre lies within ≈ r·π²/(2·segments²) of the silhouette.
  int sphereSegments = 64;
  // Speed switches (docs/performance.md "GL raster capture" measures each):
  // clear each face's scissored rectangle before its draws instead of the whole atlas (the other
  // texels are never read: the reduction drops them, and a tile without a point is skipped); off:
  // on llvmpipe a scissored clear costs more than one clear of the whole atlas (res 16: 1.0–1.3 s
  // against 0.8–1.0 s per 2,000 points), though it writes fewer bytes;
  bool clearPerFace = false;
  // the projection fetches one texel (centre direction, solid angle) per cube texel and forms the
  // four weights Y_i × solid angle itself, instead of fetching the weights and the centre;
  bool projectFromSolidAngle = true;
  // an RGBA16F atlas instead of RGBA32F (half the bytes written and read; radiance rounded to
  // 11 significant bits and limited to 65504).
  bool halfFloatAtlas = false;
  bool debugContext = false;
};

class GlCapture {
 public:
  // Makes a GL 3.3 core headless context and uploads the static geometry of `scene` (world
  // space, one vertex buffer). The Scene is read here only.
  static Result<std::unique_ptr<GlCapture>> create(const Scene& scene, const GlCaptureSetup& setup = {});
  ~GlCapture();

  // Uploads what surfaces and the sky send (replaces the previous field).
  Status setRadiance(const GlRadianceScene& field);

  // L1 SH per point (CaptureResult as the Embree backend fills it; stats.rays counts cube
  // texels above each point's normal, the rays the Embree Cube sampler would trace).
  // Only the Cube sampler without jitter: options.sampler, jitter, adaptiveRays and
  // hemisphereSamples are refused; threads is ignored.
  Result<CaptureResult> capture(const std::vector<CapturePoint>& points, const CaptureOptions& options);

  // "GL 4.5 (Core Profile) Mesa ..., llvmpipe ..., egl-surfaceless".
  std::string deviceInfo() const;

  struct Impl;

 private:
  explicit GlCapture(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace glim::cook
