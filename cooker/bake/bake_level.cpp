#include "cooker/bake/bake_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/encode/encode_lightmap.h"
#include "cooker/pack/target_profile.h"
#include "cooker/probes/bake_probes.h"
#include "cooker/probes/encode_probes.h"
#include "cooker/probes/probes_csv.h"
#include "cooker/report/image_file.h"
#include "cooker/shadow/distance_field.h"
#include "cooker/shadow/shadow_map.h"
#include "cooker/shadow/static_shadow_format.h"
#include "cooker/texels/texels.h"

namespace glim::cook {

namespace {

class StageTimer {
 public:
  explicit StageTimer(BakeReport& r) : report_(r) {}
  void done(const std::string& name) {
    auto now = std::chrono::steady_clock::now();
    report_.stages.push_back({name, std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }

 private:
  BakeReport& report_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

Status dump(const std::string& dir, const LightmapLighting& lighting, const TexelSet& texels,
            const EncodedLightmap& encoded) {
  std::error_code ec;
  const std::vector<std::vector<glm::vec3>> acc = accumulatedIrradiance(lighting, texels);
  for (size_t pg = 0; pg < lighting.sh.size(); ++pg) {
    const std::string pageDir = dir + "/page" + std::to_string(pg);
    std::filesystem::create_directories(pageDir, ec);
    if (ec) return makeError(pageDir + ": cannot create: " + ec.message());
    const int n = lighting.pageSize;
    const size_t count = size_t(n) * size_t(n);
    auto rgb = [&](const std::vector<glm::vec3>& v) {
      std::vector<float> f(count * 3);
      for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c) f[i * 3 + size_t(c)] = v[i][c];
      return f;
    };
    if (auto s = writeExr(pageDir + "/irradiance.exr", n, n, 3, rgb(acc[pg]), {"R", "G", "B"}); !s) return s;
    std::vector<float> sh(count * 12);
    std::vector<std::string> names;
    for (char k : {'0', '1', '2', '3'})
      for (char c : {'R', 'G', 'B'}) names.push_back(std::string{'L', k, '.', c});
    for (size_t i = 0; i < count; ++i)
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c) sh[i * 12 + size_t(k * 3 + c)] = lighting.sh[pg][i].c[size_t(k)][c];
    if (auto s = writeExr(pageDir + "/sh.exr", n, n, 12, sh, names); !s) return s;
    for (size_t p = 0; p < lighting.passes.size(); ++p) {
      std::string name = pageDir + "/irradiance_pass" + std::to_string(lighting.passes[p].pass) + ".exr";
      if (auto s = writeExr(name, n, n, 3, rgb(lighting.passIrradiance[p][pg]), {"R", "G", "B"}); !s) return s;
    }
    std::vector<uint8_t> valid(count);
    for (size_t i = 0; i < count; ++i) {
      switch (texels.pages[pg].texels[i].state) {
        case TexelState::Covered: valid[i] = 255; break;
        case TexelState::Conservative: valid[i] = 160; break;
        case TexelState::Invalid: valid[i] = 64; break;
        case TexelState::Empty: valid[i] = 0; break;
      }
    }
    if (auto s = writePng(pageDir + "/valid.png", n, n, 1, valid); !s) return s;
    // Where pass 1 captured (255) and where it interpolated (128) the valid texels.
    std::vector<uint8_t> captured(count, 0);
    for (size_t i = 0; i < count; ++i)
      if (texels.pages[pg].texels[i].valid()) captured[i] = lighting.captured[pg][i] ? 255 : 128;
    if (auto s = writePng(pageDir + "/captured.png", n, n, 1, captured); !s) return s;
    if (auto s = writePng(pageDir + "/lightmap0.png", n, n, 4, encoded.pages[pg].image0); !s) return s;
    if (auto s = writePng(pageDir + "/lightmap1.png", n, n, 4, encoded.pages[pg].image1); !s) return s;
  }
  return {};
}

}  // namespace

LightmapCapturePreset lightmapCapturePreset(BakeQuality quality) {
  // Measured on the gazebo's sky occlusion (docs/performance.md): at the same ray count the
  // hemisphere sampler has 0.54-0.74x the plain cube's RMSE and no bias, and 2 levels of
  // interpolation at 5 % skip 40-67 % of the texels without raising the RMSE.
  LightmapCapturePreset p;
  p.sampler = CaptureSampler::Hemisphere;
  p.interpolationPasses = 2;
  p.interpolationThreshold = quality == BakeQuality::High ? 0.02f : 0.05f;
  return p;
}

Result<format::Level> bakeLevel(const Scene& scene, const BakeOptions& options, BakeReport& report) {
  auto start = std::chrono::steady_clock::now();
  StageTimer timer(report);
  const std::string name = scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
  if (options.cubeResolution < 0 || options.cubeResolution > 512)
    return makeError(name + ": --cube-res must be in [1, 512], got " + std::to_string(options.cubeResolution));
  if (options.bounces < -1 || options.bounces > 1000)
    return makeError(name + ": --bounces must be auto or in [0, 1000], got " + std::to_string(options.bounces));
  if (options.threads < 0 || options.threads > 4096)
    return makeError(name + ": --threads must be in [0, 4096], got " + std::to_string(options.threads));
  if (options.hemisphereSamples < 0 || options.hemisphereSamples > 1 << 20)
    return makeError(name + ": --samples must be in [1, 1048576], got " + std::to_string(options.hemisphereSamples));
  if (options.interpolationPasses < -1 || options.interpolationPasses > 8)
    return makeError(name + ": --interpolation must be in [0, 8], got " + std::to_string(options.interpolationPasses));
  if (!(options.interpolationThreshold >= -1.0f) || options.interpolationThreshold > 10.0f ||
      (options.interpolationThreshold < 0.0f && options.interpolationThreshold != -1.0f))
    return makeError(name + ": --interpolation-threshold must be in [0, 10], got " + fmt(options.interpolationThreshold));
  if (!(options.adaptiveTolerance <= 1.0f) || (options.adaptiveTolerance < 0.0f && options.adaptiveTolerance != -1.0f))
    return makeError(name + ": --adaptive-tolerance must be in [0, 1], got " + fmt(options.adaptiveTolerance));

  std::vector<uint32_t> levelInstanceOf;
  auto packed = pack::packScene(scene, options.pack, &levelInstanceOf);
  if (!packed) return packed.error();
  format::Level level = std::move(*packed);
  timer.done("pack");

  const pack::TargetProfile& profile = pack::targetProfile(options.pack.target);
  AtlasOptions ao;
  ao.texelsPerMeter = options.texelsPerMeter > 0.0f ? options.texelsPerMeter : scene.texelsPerMeter.value_or(4.0f);
  ao.maxPageSize = int(profile.maxLightmapPage);
  auto atlas = packAtlas(scene, ao);
  if (!atlas) return makeError(name + ": " + atlas.message());
  for (const std::string& w : atlas->warnings) report.warnings.push_back(name + ": " + w);
  report.pages = atlas->pageCount;
  report.pageSize = atlas->pageSize;
  report.occupancy = atlas->occupancy;
  timer.done("atlas");

  auto setMeta = [&](const std::string& key, const std::string& value) {
    for (auto& [k, v] : level.meta.entries)
      if (k == key) { v = value; return; }
    level.meta.entries.emplace_back(key, value);
  };

  auto capture = makeEmbreeCapture(scene);
  if (!capture) return makeError(name + ": " + capture.message());
  timer.done("ray-tracing scene");

  const int cubeResolution = options.cubeResolution > 0 ? options.cubeResolution
                             : options.quality == BakeQuality::Draft ? 16
                             : options.quality == BakeQuality::High  ? 64
                                                                     : 32;
  report.cubeResolution = cubeResolution;

  // The whole-level shadow map from the sun: the distance field's and the probes' static shadow.
  std::optional<ShadowMap> shadowMap;
  DistanceFieldOptions dfo;
  dfo.mode = options.staticShadowRays ? DistanceFieldOptions::Mode::Rays : DistanceFieldOptions::Mode::ShadowMap;
  dfo.threads = options.threads;
  if (scene.sun()) {
    ShadowMapOptions mo;
    mo.resolution = options.shadowMapResolution > 0 ? options.shadowMapResolution
                    : options.quality == BakeQuality::Draft ? 4096 : 8192;
    mo.threads = options.threads;
    auto map = renderSunShadowMap(scene, mo);
    if (map) {
      shadowMap = std::move(*map);
      timer.done("shadow map");
    } else {
      report.notes.push_back("static shadow: skipped, " + map.message());
    }
  } else {
    report.notes.push_back("static shadow: skipped, the scene has no directional light");
  }
  std::vector<std::vector<uint8_t>> shadowDf;
  std::optional<ShadowDistanceField> distanceField;

  LightmapLighting lighting;
  TexelSet texels;
  EncodedLightmap encoded;
  const bool lightmapped = !atlas->entries.empty();
  if (!lightmapped) {
    report.notes.push_back("lightmap: skipped, nothing is lightmapped (no static instance has TEXCOORD_1)");
    setMeta("lighting", "not baked: no static instance has lightmap UVs (TEXCOORD_1)");
  } else {
    texels = rasterizeTexels(scene, *atlas);
    BackFaceOptions bo;
    bo.threads = options.threads;
    bo.normalOffset = defaultNormalOffset(scene);
    invalidateBackFacingTexels(texels, **capture, bo);
    TexelStats ts = texels.stats();
    report.texels = ts.covered + ts.conservative + ts.invalid;
    report.validTexels = ts.valid();
    report.invalidTexels = ts.invalid;
    report.conservativeTexels = ts.conservative;
    timer.done("texels");

    RadiosityOptions ro;
    ro.cubeResolution = cubeResolution;
    ro.autoEpsilon = options.quality == BakeQuality::Draft ? 1e-2 : options.quality == BakeQuality::High ? 1e-4 : 1e-3;
    ro.jitter = options.quality == BakeQuality::High;
    const LightmapCapturePreset preset = lightmapCapturePreset(options.quality);
    ro.sampler = options.sampler.value_or(preset.sampler);
    ro.hemisphereSamples = options.hemisphereSamples;
    ro.interpolationPasses = options.interpolationPasses >= 0 ? options.interpolationPasses : preset.interpolationPasses;
    ro.interpolationThreshold =
        options.interpolationThreshold >= 0.0f ? options.interpolationThreshold : preset.interpolationThreshold;
    ro.oneSidedInterpolation = options.oneSidedInterpolation;
    ro.adaptiveRays = options.adaptiveRays;
    if (options.adaptiveTolerance >= 0.0f) ro.adaptiveTolerance = options.adaptiveTolerance;
    if (ro.adaptiveRays && ro.sampler != CaptureSampler::Hemisphere)
      return makeError(name + ": --adaptive-rays needs the hemisphere sampler (--sampler hemisphere)");
    {
      const int rows = ro.hemisphereSamples > 0 ? std::max(1, int(std::lround(std::sqrt(ro.hemisphereSamples / 3.0))))
                                                : cubeResolution;
      report.sampler = ro.sampler == CaptureSampler::Hemisphere
                           ? "hemisphere " + std::to_string(3 * rows * rows) + " rays"
                           : std::string(ro.jitter ? "jittered " : "") + "cube " + std::to_string(cubeResolution);
      if (ro.interpolationPasses > 0 && ro.interpolationThreshold > 0.0f)
        report.sampler += ", interpolation " + std::to_string(ro.interpolationPasses) + " (threshold " +
                          fmt(ro.interpolationThreshold) + (ro.oneSidedInterpolation ? ", one-sided" : "") + ")";
      if (ro.adaptiveRays) report.sampler += ", adaptive rays (tolerance " + fmt(ro.adaptiveTolerance) + ")";
    }
    ro.bounces = options.bounces;
    ro.threads = options.threads;
    if (options.progress)
      ro.progress = [&](int pass, size_t done, size_t all) {
        options.progress("pass " + std::to_string(pass), all ? double(done) / double(all) : 1.0);
      };
    lighting = bakeLightmap(scene, *atlas, texels, **capture, ro);
    for (const std::string& n : lighting.notes) report.notes.push_back(n);
    report.passes = lighting.passes;
    report.rays = lighting.rays;
    timer.done("radiosity");

    if (shadowMap) {
      auto df = bakeShadowDistanceField(scene, texels, dfo.mode == DistanceFieldOptions::Mode::Rays ? nullptr : &*shadowMap,
                                        capture->get(), dfo);
      if (!df) return df.error();
      distanceField = std::move(*df);
      shadowDf = distanceField->pages;
      report.shadowEdgeTexels = distanceField->stats.edgeTexels;
      describeStaticShadow(level.staticShadow, *shadowMap, dfo);
      level.hasStaticShadow = true;
      level.meta.bakedEffects |= format::kBakedStaticShadow;
      setMeta("staticShadow", std::string("baked: distance field ") + std::to_string(dfo.gridSamples) + "x" +
                                  std::to_string(dfo.gridSamples) + " samples on a " + fmt(dfo.squareSize) +
                                  " m square per texel, tested against a " + std::to_string(shadowMap->size) +
                                  "² shadow map" + (dfo.mode == DistanceFieldOptions::Mode::Rays ? " (reference mode: rays)" : ""));
      timer.done("distance field");
    }
    encoded = encodeLightmap(lighting, texels, shadowDf);
    report.maxLuma = encoded.maxLuma;
    report.clippedL0 = encoded.clippedL0;
    report.clippedL1 = encoded.clippedL1;
    for (const EncodedLightmapPage& p : encoded.pages) {
      format::LightmapPage page;
      page.width = page.height = uint32_t(p.size);
      page.image0 = p.image0;
      page.image1 = p.image1;
      level.lightmapPages.push_back(std::move(page));
    }
    for (const AtlasEntry& e : atlas->entries) {
      uint32_t li = levelInstanceOf[size_t(e.instance)];
      if (li == format::kNone) continue;
      format::Instance& inst = level.instances[li];
      inst.lighting = format::InstanceLighting::Lightmapped;
      inst.lightmapPage = uint32_t(e.page);
      inst.lightmapScaleOffset = {e.scale.x, e.scale.y, e.offset.x, e.offset.y};
    }
    level.meta.bakedEffects |= format::kBakedLightmap;
    level.meta.lumaMin = 0.0f;
    level.meta.lumaMax = encoded.maxLuma;
    level.meta.texelsPerMeter = ao.texelsPerMeter;
    level.meta.bounceCount = lighting.passes.empty() ? 0u : uint32_t(lighting.passes.back().pass - 1);
    setMeta("lighting", "baked: " + std::to_string(lighting.passes.size()) + " passes, cube " +
                            std::to_string(cubeResolution) + ", " + std::to_string(report.validTexels) +
                            " valid texels, luma range " + fmt(encoded.maxLuma));
    std::string skipped;
    for (const std::string& n : lighting.notes) skipped += (skipped.empty() ? "" : "; ") + n;
    if (!skipped.empty()) setMeta("lightingNotes", skipped);
    timer.done("encode");
  }

  // The irradiance volume, captured with the final lighting (sky and emitters alone when
  // nothing was lightmapped), with a binary sun visibility per probe.
  ProbeBakeOptions po;
  po.cubeResolution = cubeResolution;
  po.jitter = options.quality == BakeQuality::High;
  po.threads = options.threads;
  if (options.progress)
    po.progress = [&](size_t done, size_t all) { options.progress("probes", all ? double(done) / double(all) : 1.0); };
  SunVisibilityFn sunVisible;  // empty: one ray per probe (no sun: no shadow at all)
  if (shadowMap) sunVisible = [&shadowMap](const glm::vec3& p) { return shadowMap->lit(p); };
  auto probes = bakeProbes(scene, **capture, finalRadiance(scene, *atlas, lighting), sunVisible, po);
  if (!probes) return makeError(name + ": " + probes.message());
  for (const std::string& n : probes->notes) report.notes.push_back(n);
  for (const std::string& w : probes->warnings) report.warnings.push_back(name + ": " + w);
  report.probes = probes->probes;
  report.invalidProbes = probes->invalidProbes;
  report.rays += probes->rays;
  ProbeEncodeStats probeStats;
  level.probeGrids = makeProbeGrids(*probes, &probeStats);
  if (!probeStats.warning().empty()) report.warnings.push_back(name + ": " + probeStats.warning());
  if (!level.probeGrids.empty()) {
    level.meta.bakedEffects |= format::kBakedProbes;
    setMeta("probes", "baked: " + std::to_string(probes->probes) + " probes in " +
                          std::to_string(level.probeGrids.size()) + " grid(s), " +
                          std::to_string(probes->invalidProbes) + " invalid, static shadow from the sun's shadow map");
  } else {
    setMeta("probes", "not baked: no probe volume given and no dynamic or probe-lit static content");
  }
  timer.done("probes");
  if (scene.sun() && !distanceField)
    setMeta("staticShadow", "not baked for the lightmap (nothing is lightmapped); the probes carry the sun's shadow");

  if (!options.dumpDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.dumpDir, ec);
    if (ec) return makeError(options.dumpDir + ": cannot create: " + ec.message());
    if (lightmapped)
      if (auto st = dump(options.dumpDir, lighting, texels, encoded); !st) return st.error();
    if (auto st = writeProbesCsv(options.dumpDir + "/probes.csv", *probes); !st) return st.error();
    if (distanceField)
      if (auto st = writeShadowDfPngs(options.dumpDir, *distanceField); !st) return st.error();
    if (shadowMap)
      if (auto st = writeShadowMapPng(options.dumpDir + "/shadowmap.png", *shadowMap); !st) return st.error();
    timer.done("dump");
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return level;
}

}  // namespace glim::cook
