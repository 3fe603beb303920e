// Sky occlusion of the gazebo (../shared/assets/gazebo, lightmapper.h's example scene):
// time and error of the lightmap capture per cube resolution and sample strategy,
// against a converged reference. Sky only — uniform radiance 1, no sun, no emitters, one
// pass — so the baked quantity is the sky visibility V = E/π per valid texel, E the
// irradiance along the texel normal from the stored L1 SH (what the runtime shows).
//
// build/bin/bench_gazebo [--runs N] [--runs-large N (res >= 32)] [--threads T] [--texels-per-meter X] [--res 8,16,32]
//                        [--strategies cube,gl,jitter,hemi,cube+interp,hemi+interp,hemi+interp+adapt,hemi+interp+onesided,
//                                      hemi+interp+onesided+linear,gl+normal,cube+twist,...]
//                        [--interpolation K] [--threshold T] [--ref-rows R] [--ref-stride S]
//                        [--ref-sampler hemisphere|cube] [--ref-cache FILE]
//
// The reference: two independent stratified hemisphere estimates with 3·R² rays per texel
// (different seeds), averaged, on every S-th valid texel; the RMSE between the two says how
// far the average is from converged (RMSE(a − b)/2). Errors are measured on those texels.
// --ref-sampler cube makes the reference a plain cube of R per face instead, the way
// lightmapper.h's figures compare hemicube 64 with hemicube 128.
// --ref-cache FILE keeps the reference between runs (it is most of a short run's time): read
// when FILE holds one made with the same texels and reference options, else computed and written.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/capture/gl_radiance_capture.h"
#include "cooker/import/import.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"
#include "runtime/math/color.h"

namespace {

using namespace glim::cook;
constexpr double kPi = 3.14159265358979323846;
constexpr double kLightmapperSeconds = 47.0;  // lightmapper.h's defaults on this machine class

struct Strategy {
  std::string name;
  CaptureSampler sampler = CaptureSampler::Cube;
  bool jitter = false;
  bool gl = false;        // gl: the cube texels rendered by the GL raster capture
  bool interpolate = false;
  bool adaptive = false;  // +adapt: adaptive ray count (first batch of 1/4, stop where unanimous)
  bool oneSided = false;  // +onesided: one-sided interpolation at chart edges and holes
  bool linear = false;    // +linear: the linear interpolation test
  CubeFrame frame = CubeFrame::World;  // +normal / +twist: turned cubes (cube_sh.h; cube and gl)
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// CPU time of the whole process (all threads): on a machine shared with other jobs, CPU time
// divided by the thread count estimates the wall time the same work takes on an idle one.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double visibility(const glim::math::Sh1Rgb& sh, const glm::vec3& normal) {
  return double(glim::math::luma(glm::max(glim::math::shIrradiance(sh, normal), glm::vec3(0.0f)))) / kPi;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "bench_gazebo: %s\nusage: bench_gazebo [--runs N] [--runs-large N] [--threads T] [--texels-per-meter X] [--res 8,16,32]\n"
               "         [--strategies cube,gl,jitter,hemi,cube+interp,gl+interp,hemi+interp] [--interpolation K] [--threshold T]\n"
               "         [--ref-rows R] [--ref-stride S] [--ref-sampler hemisphere|cube] [--ref-cache FILE]\n",
               why);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  bool refCube = false;
  int runs = 3, runsLarge = 1, threads = 2, interpolation = 2, refRows = 64, refStride = 8;
  float texelsPerMeter = 252.0f, threshold = 0.02f;
  std::string refCache;
  std::vector<int> resolutions = {8, 16, 32};
  std::vector<std::string> strategyNames = {"cube", "jitter", "hemi", "cube+interp", "hemi+interp"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!v) return usage(("missing value after " + a).c_str());
    ++i;
    if (a == "--runs") runs = std::max(1, std::atoi(v));
    else if (a == "--runs-large") runsLarge = std::max(1, std::atoi(v));
    else if (a == "--threads") threads = std::max(1, std::atoi(v));
    else if (a == "--texels-per-meter") texelsPerMeter = float(std::atof(v));
    else if (a == "--interpolation") interpolation = std::max(0, std::atoi(v));
    else if (a == "--threshold") threshold = float(std::atof(v));
    else if (a == "--ref-rows") refRows = std::max(1, std::atoi(v));
    else if (a == "--ref-stride") refStride = std::max(1, std::atoi(v));
    else if (a == "--ref-sampler") refCube = std::string(v) == "cube";
    else if (a == "--strategies") strategyNames = split(v);
    else if (a == "--ref-cache") refCache = v;
    else if (a == "--res") {
      resolutions.clear();
      for (const std::string& r : split(v)) resolutions.push_back(std::max(1, std::atoi(r.c_str())));
    } else return usage(("unknown option " + a).c_str());
  }
  if (!(texelsPerMeter > 0.0f)) return usage("--texels-per-meter must be positive");

  const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  if (!std::filesystem::exists(path)) {
    std::printf("bench_gazebo: skipped, %s is absent (../shared not checked out)\n", path.c_str());
    return 0;
  }
  auto imported = importScene(path);
  if (!imported) {
    std::fprintf(stderr, "bench_gazebo: %s\n", imported.message().c_str());
    return 2;
  }
  Scene scene = std::move(*imported);
  // Sky only: uniform radiance 1, nothing else emits.
  scene.sky = Sky{};
  scene.sky.type = SkyType::Constant;
  scene.sky.radiance = glm::vec3(1.0f);
  scene.lights.clear();
  scene.shapeLights.clear();
  for (Material& m : scene.materials) m.emissive = glm::vec3(0.0f);

  AtlasOptions ao;
  ao.texelsPerMeter = texelsPerMeter;
  ao.maxPageSize = 4096;
  auto atlas = packAtlas(scene, ao);
  if (!atlas) {
    std::fprintf(stderr, "bench_gazebo: %s: %s\n", path.c_str(), atlas.message().c_str());
    return 2;
  }
  auto capture = makeEmbreeCapture(scene);
  if (!capture) {
    std::fprintf(stderr, "bench_gazebo: %s\n", capture.message().c_str());
    return 2;
  }
  TexelSet texels = rasterizeTexels(scene, *atlas);
  BackFaceOptions bo;
  bo.threads = threads;
  bo.normalOffset = defaultNormalOffset(scene);
  invalidateBackFacingTexels(texels, **capture, bo);
  const TexelStats ts = texels.stats();
  std::printf("gazebo: %s, %d page(s) of %d², %.1f texels/m: %zu valid texels (%zu conservative), %zu invalid\n",
              path.c_str(), atlas->pageCount, atlas->pageSize, double(texelsPerMeter), ts.valid(), ts.conservative,
              ts.invalid);

  // Every valid texel in page order (as the bake gathers them); the reference subset.
  struct Texel {
    size_t page, index;
  };
  std::vector<Texel> valid;
  for (size_t pg = 0; pg < texels.pages.size(); ++pg)
    for (size_t i = 0; i < texels.pages[pg].texels.size(); ++i)
      if (texels.pages[pg].texels[i].valid()) valid.push_back({pg, i});
  std::vector<Texel> subset;
  std::vector<CapturePoint> refPoints;
  for (size_t k = 0; k < valid.size(); k += size_t(refStride)) {
    subset.push_back(valid[k]);
    const LightmapTexel& t = texels.pages[valid[k].page].texels[valid[k].index];
    refPoints.push_back({t.position, t.geometricNormal, false});
  }
  RadianceFn sky = [](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  };
  std::vector<double> reference(subset.size());
  // The cache's key: everything the reference depends on.
  std::string cacheKey;
  {
    char key[160];
    std::snprintf(key, sizeof key, "bench_gazebo reference v1 %zu %zu %g %d %d %d", valid.size(), subset.size(),
                  double(texelsPerMeter), refRows, refStride, int(refCube));
    cacheKey = key;
  }
  bool cached = false;
  if (!refCache.empty()) {
    std::ifstream in(refCache, std::ios::binary);
    std::string line;
    if (in && std::getline(in, line) && line == cacheKey &&
        in.read(reinterpret_cast<char*>(reference.data()), std::streamsize(reference.size() * sizeof(double)))) {
      cached = true;
      std::printf("reference: %zu texels (every %d-th valid), %s rows %d, read from %s\n", subset.size(), refStride,
                  refCube ? "cube" : "hemisphere", refRows, refCache.c_str());
    }
  }
  if (!cached) {
    CaptureOptions co;
    co.sampler = refCube ? CaptureSampler::Cube : CaptureSampler::Hemisphere;
    co.cubeResolution = refRows;
    co.threads = threads;
    co.occlusionOnly = true;
    co.normalOffset = defaultNormalOffset(scene);
    co.seed = 1000003;
    auto start = std::chrono::steady_clock::now();
    CaptureResult a = (*capture)->capture(refPoints, sky, co);
    co.seed = 2000003;
    if (refCube) co.cubeResolution = refRows / 2;  // plain cube: no seed; compare with half the resolution
    CaptureResult b = (*capture)->capture(refPoints, sky, co);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double sq = 0.0, maxDiff = 0.0;
    for (size_t k = 0; k < subset.size(); ++k) {
      const glm::vec3 n = texels.pages[subset[k].page].texels[subset[k].index].normal;
      const double va = visibility(a.sh[k], n), vb = visibility(b.sh[k], n);
      reference[k] = refCube ? va : 0.5 * (va + vb);
      sq += (va - vb) * (va - vb);
      maxDiff = std::max(maxDiff, std::abs(va - vb));
    }
    const double rmsAB = std::sqrt(sq / double(std::max<size_t>(1, subset.size())));
    if (refCube) {
      std::printf("reference: %zu texels (every %d-th valid), plain cube %d (lightmapper.h's way: the same method at a\n"
                  "  higher resolution, biased where edges follow texel rows), %.1f s; cube %d against it: RMSE %.5f, max %.4f\n",
                  subset.size(), refStride, refRows, seconds, refRows / 2, rmsAB, maxDiff);
    } else {
      std::printf("reference: %zu texels (every %d-th valid), 2 x %d hemisphere rays each (seeds differ), %.1f s\n",
                  subset.size(), refStride, 3 * refRows * refRows, seconds);
      std::printf("  RMSE(a - b) %.5f, max |a - b| %.4f: the average is within ~%.5f RMS of converged\n", rmsAB, maxDiff,
                  0.5 * rmsAB);
    }
    if (!refCache.empty()) {
      std::ofstream o(refCache, std::ios::binary | std::ios::trunc);
      o << cacheKey << '\n';
      o.write(reinterpret_cast<const char*>(reference.data()), std::streamsize(reference.size() * sizeof(double)));
      if (!o) std::fprintf(stderr, "bench_gazebo: could not write the reference cache %s\n", refCache.c_str());
    }
  }

  std::vector<Strategy> strategies;
  for (const std::string& n : strategyNames) {
    // A sampler (cube, jitter, hemi), then modifiers: +interp, +onesided and +linear (need +interp), +adapt (needs hemi).
    Strategy s;
    s.name = n;
    std::vector<std::string> parts;
    {
      std::stringstream ss(n);
      for (std::string part; std::getline(ss, part, '+');) parts.push_back(part);
    }
    if (parts.empty()) return usage("empty strategy");
    if (parts[0] == "cube") {
    } else if (parts[0] == "gl") s.gl = true;
    else if (parts[0] == "jitter") s.jitter = true;
    else if (parts[0] == "hemi") s.sampler = CaptureSampler::Hemisphere;
    else return usage(("unknown strategy " + n).c_str());
    for (size_t k = 1; k < parts.size(); ++k) {
      if (parts[k] == "interp") s.interpolate = true;
      else if (parts[k] == "adapt") s.adaptive = true;
      else if (parts[k] == "onesided") s.oneSided = true;
      else if (parts[k] == "linear") s.linear = true;
      else if (parts[k] == "normal") s.frame = CubeFrame::Normal;
      else if (parts[k] == "twist") s.frame = CubeFrame::Twisted;

      else return usage(("unknown strategy modifier " + parts[k] + " in " + n).c_str());
    }
    if (s.oneSided && !s.interpolate) return usage(("+onesided needs +interp: " + n).c_str());
    if (s.linear && !s.interpolate) return usage(("+linear needs +interp: " + n).c_str());
    if (s.adaptive && s.sampler != CaptureSampler::Hemisphere) return usage(("+adapt needs hemi: " + n).c_str());
    if (s.frame != CubeFrame::World && s.sampler != CaptureSampler::Cube) return usage(("+normal and +twist turn a cube: " + n).c_str());
    strategies.push_back(s);
  }
  // "gl": the cube texels rendered by the GL raster capture (cooker/capture/gl_radiance_capture.h).
  std::unique_ptr<GlRadianceCapture> glCapture;
  for (const Strategy& st : strategies)
    if (st.gl && !glCapture) {
      auto gl = GlRadianceCapture::create(scene, **capture);
      if (!gl) return usage(("gl: " + gl.message()).c_str());
      glCapture = std::move(*gl);
      std::printf("gl: %s\n", glCapture->deviceInfo().c_str());
    }

  std::printf("\n%d thread(s), median of %d run(s) (%d at res >= 32); interpolation %d passes, threshold %g; lightmapper.h: 47 s\n"
              "(x of 47 s uses CPU s / threads: the wall time on an idle machine; wall s is what this one gave)\n",
              threads, runs, runsLarge, interpolation, double(threshold));
  std::printf("| res | strategy | valid texels | captured | rays | wall s | CPU s | CPU s / threads | x of 47 s | RMSE | max abs err | mean V |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int res : resolutions) {
    for (const Strategy& st : strategies) {
      RadiosityOptions ro;
      ro.cubeResolution = res;
      ro.bounces = 0;
      ro.threads = threads;
      ro.jitter = st.jitter;
      ro.sampler = st.sampler;
      ro.cubeFrame = st.frame;
      ro.interpolationPasses = st.interpolate ? interpolation : 0;
      ro.interpolationThreshold = st.interpolate ? threshold : 0.0f;
      ro.oneSidedInterpolation = st.oneSided;
      ro.linearInterpolationTest = st.linear;
      ro.adaptiveRays = st.adaptive;
      std::vector<double> times, cpu;
      LightmapLighting lighting;
      const int repeat = res >= 32 ? runsLarge : runs;
      for (int r = 0; r < repeat; ++r) {
        auto start = std::chrono::steady_clock::now();
        const double cpuStart = processCpuSeconds();
        lighting = bakeLightmap(scene, *atlas, texels, st.gl ? static_cast<const RadianceCapture&>(*glCapture) : **capture, ro);
        cpu.push_back(processCpuSeconds() - cpuStart);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
      double sq = 0.0, maxErr = 0.0, sumV = 0.0, sqCaptured = 0.0;
      size_t refCaptured = 0;
      for (size_t k = 0; k < subset.size(); ++k) {
        const glm::vec3 n = texels.pages[subset[k].page].texels[subset[k].index].normal;
        const double e = visibility(lighting.sh[subset[k].page][subset[k].index], n) - reference[k];
        sq += e * e;
        maxErr = std::max(maxErr, std::abs(e));
        if (lighting.captured[subset[k].page][subset[k].index]) {
          sqCaptured += e * e;
          ++refCaptured;
        }
      }
      for (const Texel& t : valid)
        sumV += visibility(lighting.sh[t.page][t.index], texels.pages[t.page].texels[t.index].normal);
      const double seconds = median(times), cpuSeconds = median(cpu), idle = cpuSeconds / threads;
      const PassReport& pass = lighting.passes.front();
      std::printf("| %d | %s | %zu | %zu | %.1f M | %.2f | %.2f | %.2f | %.3f | %.5f | %.4f | %.4f |\n", res,
                  st.name.c_str(), valid.size(), pass.captured, double(lighting.rays) * 1e-6, seconds, cpuSeconds, idle,
                  idle / kLightmapperSeconds,
                  std::sqrt(sq / double(std::max<size_t>(1, subset.size()))), maxErr,
                  sumV / double(std::max<size_t>(1, valid.size())));
      if (st.interpolate) {
        std::printf("|   | (captured: %zu on the coarse grid, %zu at chart edges or holes, %zu where neighbours disagree) |\n",
                    pass.captured - pass.refinedAtEdges - pass.refinedByValue, pass.refinedAtEdges, pass.refinedByValue);
        const size_t refInterpolated = subset.size() - refCaptured;
        std::printf("|   | (RMSE on the %zu captured reference texels %.5f, on the %zu interpolated %.5f) |\n", refCaptured,
                    std::sqrt(sqCaptured / double(std::max<size_t>(1, refCaptured))), refInterpolated,
                    std::sqrt((sq - sqCaptured) / double(std::max<size_t>(1, refInterpolated))));
      }
      if (st.adaptive) {
        std::printf("|   | (adaptive rays: %zu of %zu captured points stopped after the first quarter) |\n", pass.earlyStops,
                    pass.captured);
        // The early stop's own error: on the reference texels, the same capture with and without it
        // (same seed, so the texels that go on are bit-identical); where it stopped, how far its
        // first-batch estimate is from the full one and from the reference.
        CaptureOptions co;
        co.sampler = CaptureSampler::Hemisphere;
        co.cubeResolution = res;
        co.threads = threads;
        co.occlusionOnly = true;
        co.normalOffset = defaultNormalOffset(scene);
        const CaptureResult full = (*capture)->capture(refPoints, sky, co);
        co.adaptiveRays = true;
        const CaptureResult early = (*capture)->capture(refPoints, sky, co);
        size_t stopped = 0, differ = 0;
        double bias = 0.0, sqFull = 0.0, maxFull = 0.0, sqRef = 0.0, sqFullRef = 0.0;
        for (size_t k = 0; k < subset.size(); ++k) {
          const glm::vec3 n = texels.pages[subset[k].page].texels[subset[k].index].normal;
          const double va = visibility(early.sh[k], n), vf = visibility(full.sh[k], n);
          if (!early.stoppedEarly[k]) {
            differ += va != vf;
            continue;
          }
          ++stopped;
          bias += va - vf;
          sqFull += (va - vf) * (va - vf);
          maxFull = std::max(maxFull, std::abs(va - vf));
          sqRef += (va - reference[k]) * (va - reference[k]);
          sqFullRef += (vf - reference[k]) * (vf - reference[k]);
        }
        const double ns = double(std::max<size_t>(1, stopped));
        std::printf("|   | (early stop on the reference texels: %zu of %zu stopped; there first batch - full estimate: mean %.6f,"
                    " RMS %.5f, max %.4f; RMSE against the reference %.5f (full estimate %.5f); %zu texels that went on differ) |\n",
                    stopped, subset.size(), bias / ns, std::sqrt(sqFull / ns), maxFull, std::sqrt(sqRef / ns),
                    std::sqrt(sqFullRef / ns), differ);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
