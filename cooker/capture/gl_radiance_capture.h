// The GL raster capture behind RadianceCapture (docs/bake.md "GL raster capture"), for the
// radiosity's lightmap passes (`glimcook bake --capture gl`): capture() renders cube maps with
// GlCapture from what the radiosity last gave setSurfaceRadiance; occluded() and radianceAlong()
// — the analytic lights' shadow rays, the metals' environment captures — go to the ray-tracing
// backend the caller passes (it must outlive this object), since a rasteriser has no single rays.
//
// A failure of the GL side (a lost context, a GL error in a batch) cannot surface through the
// interface's plain results: capture() then returns zero SH, and failure() says what went wrong;
// the bake checks it after the radiosity and fails with that message.
#pragma once

#include <memory>
#include <string>

#include "cooker/capture/gl_capture.h"
#include "cooker/capture/radiance_capture.h"

namespace glim::cook {

class GlRadianceCapture final : public RadianceCapture {
 public:
  static Result<std::unique_ptr<GlRadianceCapture>> create(const Scene& scene, const RadianceCapture& rays,
                                                           const GlCaptureSetup& setup = {});

  bool rendersSurfaces() const override { return true; }
  Status setSurfaceRadiance(const SurfaceRadiance& data) const override;
  // `radiance` is not called: the points see the last setSurfaceRadiance's data.
  CaptureResult capture(const std::vector<CapturePoint>& points, const RadianceFn& radiance,
                        const CaptureOptions& options) const override;
  std::vector<uint8_t> occluded(const std::vector<ShadowRay>& rays, int threads) const override {
    return rays_.occluded(rays, threads);
  }
  std::vector<glm::vec3> radianceAlong(const std::vector<TraceRay>& rays, const RadianceFn& radiance,
                                       int threads) const override {
    return rays_.radianceAlong(rays, radiance, threads);
  }

  // Empty while every GL call succeeded; else the first failure.
  const std::string& failure() const { return failure_; }
  std::string deviceInfo() const { return gl_->deviceInfo(); }

 private:
  GlRadianceCapture(std::unique_ptr<GlCapture> gl, const RadianceCapture& rays) : gl_(std::move(gl)), rays_(rays) {}
  std::unique_ptr<GlCapture> gl_;
  const RadianceCapture& rays_;
  mutable std::string failure_;
};

}  // namespace glim::cook
