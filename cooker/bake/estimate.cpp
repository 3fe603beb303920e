#include "cooker/bake/estimate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/capture/gl_radiance_capture.h"
#include "cooker/pack/target_profile.h"
#include "cooker/probes/probe_grid.h"
#include "cooker/radiosity/bounce_convergence.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"

namespace glim::cook {

namespace {

// Share of a pass's valid texels that interpolation still captures: the coarse grid
// (1/4^K) plus the refined ones. The refined share is the sample level's measured one: at
// draft (K = 2, threshold 0.05) its passes capture 45-68 % of the valid texels, 55 % on
// average after pass 1 (docs/accuracy-vs-time.md "Estimate against the bake").
double capturedShare(int levels, float threshold) {
  if (levels <= 0 || !(threshold > 0.0f)) return 1.0;
  const double coarse = std::pow(0.25, levels);
  const double refined = threshold >= 0.05f ? 0.55 : 0.7;
  return coarse + (1.0 - coarse) * refined;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

Result<BakeEstimate> estimateBake(const Scene& scene, const BakePlan& plan, format::Target target, double raysPerSecond) {
  const std::string name = scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
  const BakeSettings& st = plan.settings;
  BakeEstimate e;
  std::vector<CapturePoint> sample;
  if (plan.on(Effect::Lightmap)) {
    AtlasOptions ao;
    ao.texelsPerMeter = st.texelsPerMeter;
    ao.maxPageSize = int(pack::targetProfile(target).maxLightmapPage);
    auto atlas = packAtlas(scene, ao);
    if (!atlas) return makeError(name + ": " + atlas.message());
    e.pages = atlas->pageCount;
    e.pageSize = atlas->pageSize;
    e.occupancy = atlas->occupancy;
    TexelSet texels = rasterizeTexels(scene, *atlas);
    e.texels = texels.stats().valid();
    // Every k-th valid texel, at most 256: the rays/s and closure sample.
    const uint64_t step = std::max<uint64_t>(1, e.texels / 256);
    uint64_t i = 0;
    for (const TexelPage& page : texels.pages)
      for (const LightmapTexel& t : page.texels)
        if (t.valid() && (i++ % step) == 0) {
          CapturePoint p;
          p.position = t.position;
          p.normal = t.normal;
          p.sampleKey = i;
          sample.push_back(p);
        }
  }
  if (plan.on(Effect::Probes)) {
    ProbePlacementOptions po;
    po.defaultSpacing = st.probeSpacing;
    po.probeBudget = size_t(st.probeBudget);
    po.spacingOverride = plan.settings.probeSpacingForced ? st.probeSpacing : 0.0f;
    po.wholeSceneVolume = plan[Effect::Probes].forced;
    auto placed = placeProbeGrids(scene, po);
    if (!placed) return placed.error();
    for (const ProbeGridLayout& g : placed->grids) e.probes += uint64_t(g.counts.x) * uint64_t(g.counts.y) * uint64_t(g.counts.z);
    // A full-sphere cube capture plus the coarse validity capture (8² per face).
    e.probeRays = e.probes * uint64_t(6 * st.cubeResolution * st.cubeResolution + 6 * 8 * 8);
  }

  e.closure = 0.0;
  if (!sample.empty()) {
    auto capture = makeEmbreeCapture(scene);
    if (!capture) return makeError(name + ": " + capture.message());
    CaptureOptions co;
    co.cubeResolution = st.cubeResolution;
    co.sampler = st.sampler;
    co.cubeFrame = st.cubeFrame;
    co.hemisphereSamples = st.hemisphereSamples;
    co.jitter = st.jitter;
    co.threads = st.threads;
    co.normalOffset = defaultNormalOffset(scene);
    co.occlusionOnly = true;
    // A unit sky: a point's irradiance / π is the share of its hemisphere that is open.
    RadianceFn sky = [](const SurfaceHit& h, const glm::vec3&) {
      return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
    };
    // --capture gl: the sample is rendered, so the rate measured is the GL capture's (its cost
    // does not depend on what the rays would hit: no closest-hit factor).
    std::unique_ptr<GlRadianceCapture> gl;
    if (st.capture == CaptureBackend::Gl) {
      auto g = GlRadianceCapture::create(scene, **capture);
      if (!g) return makeError(name + ": --capture gl: " + g.message());
      gl = std::move(*g);
      SurfaceRadiance unitSky;
      unitSky.sky = glm::vec3(1.0f);
      unitSky.shapeLightRadiance.assign(scene.shapeLights.size(), glm::vec3(0.0f));
      (void)gl->setSurfaceRadiance(unitSky);
    }
    const auto t0 = std::chrono::steady_clock::now();
    CaptureResult r = gl ? gl->capture(sample, sky, co) : (*capture)->capture(sample, sky, co);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (gl && !gl->failure().empty()) return makeError(name + ": --capture gl: " + gl->failure());
    double open = 0.0;
    for (size_t k = 0; k < sample.size(); ++k)
      open += std::clamp(double(math::shIrradiance(r.sh[k], sample[k].normal).g) / 3.14159265358979, 0.0, 1.0);
    e.closure = 1.0 - open / double(sample.size());
    e.sampledPoints = sample.size();
    if (raysPerSecond <= 0.0 && s > 0.0) {
      // Occlusion rays run faster than the closest-hit rays of the bounces; the measured
      // closest-hit cost is about 1.4x (docs/performance.md), so the estimate uses that.
      raysPerSecond = double(r.stats.rays) / s / (gl ? 1.0 : 1.4);
      e.measured = true;
    }
  }
  e.raysPerSecond = raysPerSecond;

  e.pointsPerPass = uint64_t(std::llround(double(e.texels) * capturedShare(st.interpolationPasses, st.interpolationThreshold)));
  const uint64_t passRays = e.pointsPerPass * uint64_t(st.raysPerPoint);
  e.bounceRatio = double(plan.meanAlbedo) * e.closure;
  if (plan.on(Effect::Lightmap)) {
    if (plan.on(Effect::EmissivePass)) e.raysPerPass.push_back(passRays);
    else if (plan.on(Effect::DirectLight)) e.raysPerPass.push_back(0);  // analytic point/spot lights only
    if (plan.on(Effect::Bounces)) {
      int bounces = st.bounces;
      if (bounces < 0) {
        const double q = std::clamp(e.bounceRatio, 0.0, 0.999);
        bounces = 1;
        while (bounces + 1 < st.maxPasses && q > 0.0 &&
               std::pow(q, bounces) * (1.0 - q) / (1.0 - std::pow(q, bounces + 1)) >= st.autoEpsilon)
          ++bounces;
      }
      // --later-pass-rays: a pass that sees only reflected light (pass 2 without direct light,
      // pass 3 on) traces its share of pass 1's rays, the share following the previous pass's
      // energy relative to the brightest direct pass (predicted here as bounceRatio^k), as the
      // radiosity does (laterPassShare, laterPassResolution).
      const int rows = st.sampler == CaptureSampler::Hemisphere
                           ? std::max(1, int(std::lround(std::sqrt(double(st.raysPerPoint) / 3.0))))
                           : st.cubeResolution;
      double energy = 1.0;  // of the previous pass, relative to the brightest direct pass
      for (int b = 0; b < bounces; ++b) {
        const bool reflectedOnly = b >= 1 || !plan.on(Effect::DirectLight);
        uint64_t rays = passRays;
        if (reflectedOnly && st.laterPassRays < 1.0) {
          const int r = laterPassResolution(rows, laterPassShare(st.laterPassRays, energy, 1.0));
          rays = uint64_t(double(passRays) * double(r * r) / double(rows * rows));
        }
        e.raysPerPass.push_back(rays);
        energy *= std::max(e.bounceRatio, 1e-6);
      }
    }
  }
  e.passes = int(e.raysPerPass.size());
  for (uint64_t r : e.raysPerPass) e.rays += r;
  e.rays += e.probeRays;
  e.seconds = e.raysPerSecond > 0.0 ? double(e.rays) / e.raysPerSecond : 0.0;
  return e;
}

std::string BakeEstimate::json(int indent) const {
  const std::string nl = indent > 0 ? "\n" : "", pad(size_t(indent), ' '), sp = indent > 0 ? " " : "";
  std::string passesList;
  for (size_t i = 0; i < raysPerPass.size(); ++i) passesList += (i ? "," + sp : "") + std::to_string(raysPerPass[i]);
  std::string o = "{" + nl;
  o += pad + "\"pages\":" + sp + std::to_string(pages) + "," + nl;
  o += pad + "\"pageSize\":" + sp + std::to_string(pageSize) + "," + nl;
  o += pad + "\"texels\":" + sp + std::to_string(texels) + "," + nl;
  o += pad + "\"pointsPerPass\":" + sp + std::to_string(pointsPerPass) + "," + nl;
  o += pad + "\"passes\":" + sp + std::to_string(passes) + "," + nl;
  o += pad + "\"raysPerPass\":" + sp + "[" + passesList + "]," + nl;
  o += pad + "\"probes\":" + sp + std::to_string(probes) + "," + nl;
  o += pad + "\"probeRays\":" + sp + std::to_string(probeRays) + "," + nl;
  o += pad + "\"closure\":" + sp + num(closure) + "," + nl;
  o += pad + "\"bounceRatio\":" + sp + num(bounceRatio) + "," + nl;
  o += pad + "\"rays\":" + sp + std::to_string(rays) + nl;
  return o + "}";
}

std::string BakeEstimate::timingJson() const {
  return "{\"raysPerSecond\": " + num(raysPerSecond) + ", \"measured\": " + (measured ? "true" : "false") +
         ", \"sampledPoints\": " + std::to_string(sampledPoints) + ", \"seconds\": " + num(seconds) + "}";
}

std::vector<std::string> BakeEstimate::lines() const {
  std::vector<std::string> out;
  if (texels)
    out.push_back("lightmap: " + std::to_string(pages) + " page(s) of " + std::to_string(pageSize) + "², occupancy " +
                  num(occupancy * 100.0) + " %, " + std::to_string(texels) + " texels");
  if (passes) {
    std::string l = std::to_string(passes) + " pass(es) of about " + std::to_string(pointsPerPass) +
                    " captured points each; rays per pass:";
    for (uint64_t r : raysPerPass) l += " " + std::to_string(r);
    out.push_back(l);
    out.push_back("closure " + num(closure) + " (share of the hemisphere that sees geometry), each bounce keeps about " +
                  num(bounceRatio * 100.0) + " % of the previous one");
  }
  if (probes) out.push_back(std::to_string(probes) + " probes, " + std::to_string(probeRays) + " rays");
  char b[160];
  std::snprintf(b, sizeof b, "%llu rays in all; at %.3g Mrays/s (%s) about %.3g s", (unsigned long long)rays,
                raysPerSecond * 1e-6, measured ? "measured on this machine" : "given", seconds);
  out.push_back(b);
  return out;
}

}  // namespace glim::cook
