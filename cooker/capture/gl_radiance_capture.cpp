#include "cooker/capture/gl_radiance_capture.h"

namespace glim::cook {

Result<std::unique_ptr<GlRadianceCapture>> GlRadianceCapture::create(const Scene& scene, const RadianceCapture& rays,
                                                                     const GlCaptureSetup& setup) {
  auto gl = GlCapture::create(scene, setup);
  if (!gl) return gl.error();
  return std::unique_ptr<GlRadianceCapture>(new GlRadianceCapture(std::move(*gl), rays));
}

Status GlRadianceCapture::setSurfaceRadiance(const SurfaceRadiance& data) const {
  Status s = gl_->setRadiance(data);
  if (!s && failure_.empty()) failure_ = s.message();
  return s;
}

CaptureResult GlRadianceCapture::capture(const std::vector<CapturePoint>& points, const RadianceFn& radiance,
                                         const CaptureOptions& options) const {
  (void)radiance;
  if (failure_.empty()) {
    auto r = gl_->capture(points, options);
    if (r) return std::move(*r);
    failure_ = r.message();
  }
  CaptureResult zero;
  zero.sh.assign(points.size(), math::Sh1Rgb{});
  zero.backFaceFraction.assign(points.size(), 0.0f);
  zero.stoppedEarly.assign(points.size(), 0);
  return zero;
}

}  // namespace glim::cook
