#include "cooker/bake/bake_level.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/capture/gl_radiance_capture.h"
#include "cooker/encode/encode_lightmap.h"
#include "cooker/pack/target_profile.h"
#include "cooker/probes/bake_probes.h"
#include "cooker/probes/encode_probes.h"
#include "cooker/probes/probes_csv.h"
#include "cooker/report/image_file.h"
#include "cooker/seams/seam_stitch.h"
#include "cooker/shadow/distance_field.h"
#include "cooker/shadow/shadow_map.h"
#include "cooker/shadow/static_shadow_format.h"
#include "cooker/texels/texels.h"
#include "runtime/math/lightmap_codec.h"

namespace glim::cook {

namespace {

// CPU seconds of the process, all threads: on a shared machine, a stage's CPU time says what
// it costs better than its wall time, which other jobs stretch.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

class StageTimer {
 public:
  explicit StageTimer(BakeReport& r) : report_(r) {}
  void done(const std::string& name) {
    auto now = std::chrono::steady_clock::now();
    const double cpu = processCpuSeconds();
    report_.stages.push_back({name, std::chrono::duration<double>(now - last_).count(), cpu - lastCpu_});
    last_ = now;
    lastCpu_ = cpu;
  }
  // Ends the current stage as `name`, added to an earlier stage of that name if there is one.
  void doneAgain(const std::string& name) {
    for (BakeStage& s : report_.stages)
      if (s.name == name) {
        auto now = std::chrono::steady_clock::now();
        s.seconds += std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return;
      }
    done(name);
  }

 private:
  BakeReport& report_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double lastCpu_ = processCpuSeconds();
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

std::vector<format::LightmapPage> levelPages(const EncodedLightmap& encoded) {
  std::vector<format::LightmapPage> pages;
  for (const EncodedLightmapPage& p : encoded.pages) {
    format::LightmapPage page;
    page.width = page.height = uint32_t(p.size);
    page.image0 = p.image0;
    page.image1 = p.image1;
    pages.push_back(std::move(page));
  }
  return pages;
}

// `pages` with the stitched texels put back as baked, encoded as encodeLightmap does.
std::vector<format::LightmapPage> unstitchedPages(std::vector<format::LightmapPage> pages, const StitchedTexels& original,
                                                  const TexelSet& texels, float maxLuma) {
  for (size_t pg = 0; pg < original.size(); ++pg)
    for (const auto& [i, sh] : original[pg]) {
      glm::vec3 normal = texels.pages[pg].texels[i].normal;
      if (normal == glm::vec3(0.0f)) normal = glm::vec3(0.0f, 1.0f, 0.0f);  // dilated padding, as the encoder
      const math::LightmapTexel8 t = math::encodeLightmapTexel(sh, normal, maxLuma, pages[pg].image1[size_t(i) * 4 + 2]);
      for (size_t c = 0; c < 4; ++c) {
        pages[pg].image0[size_t(i) * 4 + c] = t.a[c];
        pages[pg].image1[size_t(i) * 4 + c] = t.b[c];
      }
    }
  return pages;
}

}  // namespace


namespace {

void setMeta(std::vector<std::pair<std::string, std::string>>& entries, const std::string& key, const std::string& value) {
  for (auto& [k, v] : entries)
    if (k == key) {
      v = value;
      return;
    }
  entries.emplace_back(key, value);
}

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

// Everything the lighting stages add to a packed level; independent of the target but for
// the atlas, whose page limit is the target's.
struct BakedLighting {
  AtlasLayout atlas;
  bool lightmapped = false;
  std::vector<format::LightmapPage> pages;
  std::optional<format::StaticShadow> dfRecord;
  std::vector<format::ProbeGrid> probeGrids;
  uint32_t bakedEffects = 0;
  float lumaMax = 0.0f;
  float texelsPerMeter = 0.0f;
  uint32_t bounceCount = 0;
  std::vector<std::pair<std::string, std::string>> meta;  // set on the level in this order
  BakeReport report;  // the lighting's part
};

Result<AtlasLayout> layoutAtlas(const Scene& scene, const BakePlan& plan, format::Target target) {
  AtlasLayout empty;
  if (!plan.on(Effect::Lightmap)) return empty;
  AtlasOptions ao;
  ao.texelsPerMeter = plan.settings.texelsPerMeter;
  ao.maxPageSize = int(pack::targetProfile(target).maxLightmapPage);
  auto atlas = packAtlas(scene, ao);
  if (!atlas) return makeError(sceneName(scene) + ": " + atlas.message());
  return atlas;
}

bool sameAtlas(const AtlasLayout& a, const AtlasLayout& b) {
  if (a.pageSize != b.pageSize || a.pageCount != b.pageCount || a.entries.size() != b.entries.size()) return false;
  for (size_t i = 0; i < a.entries.size(); ++i) {
    const AtlasEntry &x = a.entries[i], &y = b.entries[i];
    if (x.instance != y.instance || x.page != y.page || x.x != y.x || x.y != y.y || x.width != y.width ||
        x.height != y.height || x.scale != y.scale || x.offset != y.offset || x.texelsPerMeter != y.texelsPerMeter)
      return false;
  }
  return true;
}

Result<BakedLighting> bakeLighting(const Scene& scene, const BakePlan& plan, const BakeOptions& options,
                                   AtlasLayout atlasIn, BakeDetail* detail, const BakeHooks& hooks) {
  const std::string name = sceneName(scene);
  const BakeSettings& st = plan.settings;
  BakedLighting out;
  out.atlas = std::move(atlasIn);
  const AtlasLayout& atlas = out.atlas;
  BakeReport& report = out.report;
  StageTimer timer(report);
  for (const std::string& w : atlas.warnings) report.warnings.push_back(name + ": " + w);
  report.pages = atlas.pageCount;
  report.pageSize = atlas.pageSize;
  report.occupancy = atlas.occupancy;
  report.work.atlasInstances = atlas.entries.size();
  timer.done("atlas");
  auto setMeta = [&](const std::string& k, const std::string& v) { cook::setMeta(out.meta, k, v); };

  const bool lightmapped = plan.on(Effect::Lightmap) && !atlas.entries.empty();
  const bool probes = plan.on(Effect::Probes);
  const PunctualLight* sun = scene.sun();
  // The sun's shadow map serves the distance field and the probes' sun visibility; forcing
  // the static shadow off leaves the probes one ray each.
  const bool shadowMapNeeded = sun && options.effect(Effect::StaticShadow) != EffectMode::Off &&
                               (plan.on(Effect::StaticShadow) || probes);
  std::unique_ptr<RadianceCapture> capture;
  if (lightmapped || probes) {
    EmbreeSceneOptions eo;
    eo.instancing = options.instancing;
    auto c = makeEmbreeCapture(scene, eo);
    if (!c) return makeError(name + ": " + c.message());
    capture = hooks.wrapCapture ? hooks.wrapCapture(std::move(*c), atlas) : std::move(*c);
    timer.done("ray-tracing scene");
  }
  report.cubeResolution = st.cubeResolution;

  DistanceFieldOptions dfo;
  dfo.mode = st.staticShadowRays ? DistanceFieldOptions::Mode::Rays : DistanceFieldOptions::Mode::ShadowMap;
  dfo.threads = st.threads;
  // Rendered where it is first needed: a bake whose radiosity comes from a work directory
  // (bake_hooks.h) does not render it for the passes.
  std::optional<ShadowMap> shadowMap;
  bool shadowMapTried = !shadowMapNeeded;
  auto sunShadowMap = [&]() -> const ShadowMap* {
    if (!shadowMapTried) {
      shadowMapTried = true;
      ShadowMapOptions mo;
      mo.resolution = st.shadowMapResolution;
      mo.threads = st.threads;
      auto map = renderSunShadowMap(scene, mo);
      if (map) {
        shadowMap = std::move(*map);
        report.work.shadowMapTexels = uint64_t(shadowMap->size) * uint64_t(shadowMap->size);
        timer.done("shadow map");
      } else {
        report.notes.push_back("static shadow: skipped, " + map.message());
      }
    }
    return shadowMap ? &*shadowMap : nullptr;
  };
  if (!shadowMapNeeded) report.notes.push_back("static shadow: skipped, " + plan[Effect::StaticShadow].reason);

  LightmapLighting lighting;
  TexelSet texels;
  std::optional<ShadowDistanceField> distanceField;
  if (!lightmapped) {
    const std::string why = plan.on(Effect::Lightmap) ? "no lightmapped instance has lightmap UVs with an area"
                                                      : plan[Effect::Lightmap].reason;
    report.notes.push_back("lightmap: skipped, " + why);
    setMeta("lighting", "not baked: " + why);
  } else {
    if (hooks.stageStarts) hooks.stageStarts("texels");
    texels = rasterizeTexels(scene, atlas);
    BackFaceOptions bo;
    bo.threads = st.threads;
    bo.normalOffset = defaultNormalOffset(scene);
    invalidateBackFacingTexels(texels, *capture, bo);
    TexelStats ts = texels.stats();
    report.texels = ts.covered + ts.conservative + ts.invalid;
    report.validTexels = ts.valid();
    report.invalidTexels = ts.invalid;
    report.conservativeTexels = ts.conservative;
    report.work.lightmapTexels = ts.valid();
    timer.done("texels");

    RadiosityOptions ro;
    ro.cubeResolution = st.cubeResolution;
    ro.autoEpsilon = st.autoEpsilon;
    ro.bounceExtrapolation = st.bounceExtrapolation;
    ro.laterPassRays = st.laterPassRays;
    ro.maxPasses = st.maxPasses;
    ro.jitter = st.jitter;
    ro.sampler = st.sampler;
    ro.cubeFrame = st.cubeFrame;
    ro.hemisphereSamples = st.hemisphereSamples;
    ro.interpolationPasses = st.interpolationPasses;
    ro.interpolationThreshold = st.interpolationThreshold;
    ro.oneSidedInterpolation = st.oneSidedInterpolation;
    ro.linearInterpolationTest = st.linearInterpolation;
    ro.adaptiveRays = st.adaptiveRays;
    ro.adaptiveTolerance = st.adaptiveTolerance;
    ro.emissivePass = plan.on(Effect::EmissivePass);
    ro.forceEmissivePass = plan[Effect::EmissivePass].forced && plan.on(Effect::EmissivePass);
    ro.directLight = plan.on(Effect::DirectLight);
    ro.bouncesOn = plan.on(Effect::Bounces);
    ro.metals = plan.on(Effect::Metals);
    report.sampler = st.sampler == CaptureSampler::Hemisphere
                         ? "hemisphere " + std::to_string(st.raysPerPoint) + " rays"
                         : std::string(st.jitter ? "jittered " : "") +
                               (st.cubeFrame == CubeFrame::Twisted  ? "twisted "
                                : st.cubeFrame == CubeFrame::Normal ? "normal-aligned "
                                                                    : "") +
                               "cube " + std::to_string(st.cubeResolution);
    if (st.interpolationPasses > 0 && st.interpolationThreshold > 0.0f)
      report.sampler += ", interpolation " + std::to_string(st.interpolationPasses) + " (threshold " +
                        fmt(st.interpolationThreshold) + (st.oneSidedInterpolation ? ", one-sided" : "") +
                        (st.linearInterpolation ? ", linear test" : "") + ")";
    if (st.adaptiveRays) report.sampler += ", adaptive rays (tolerance " + fmt(st.adaptiveTolerance) + ")";
    if (st.laterPassRays < 1.0) report.sampler += ", later passes " + fmt(float(st.laterPassRays)) + " of the rays";
    if (st.bounceExtrapolation) report.sampler += ", bounce tail";
    ro.bounces = st.bounces;
    ro.keepPassIrradiance = !options.dumpDir.empty();  // only the dump reads it
    ro.threads = st.threads;
    ro.seed = st.seed;
    if (options.progress)
      ro.progress = [&](int pass, size_t done, size_t all) {
        options.progress("pass " + std::to_string(pass), all ? double(done) / double(all) : 1.0);
      };
    ro.passStarts = hooks.radiosityPassStarts;
    if (hooks.adjustRadiosity) hooks.adjustRadiosity(ro);
    if (hooks.stageStarts) hooks.stageStarts("radiosity");
    // --capture gl: the texels' cube maps are rendered; the rest of the radiosity's rays stay on Embree.
    std::unique_ptr<GlRadianceCapture> glCapture;
    if (st.capture == CaptureBackend::Gl) {
      if (hooks.wrapCapture)
        return makeError(name + ": --capture gl does not run in a distributed bake (--shards, --work-dir); use --capture embree");
      auto gl = GlRadianceCapture::create(scene, *capture);
      if (!gl) return makeError(name + ": --capture gl: " + gl.message());
      glCapture = std::move(*gl);
      report.sampler += ", GL raster (" + glCapture->deviceInfo() + ")";
      const std::string device = glCapture->deviceInfo();
      if (device.find("llvmpipe") != std::string::npos || device.find("softpipe") != std::string::npos)
        report.notes.push_back("--capture gl: the GL context is Mesa's software rasteriser, where the rays of --capture embree "
                               "are faster (3-6x on light scenes, 50-60x on dense meshes: docs/performance.md \"GL raster "
                               "capture\"); --capture gl is for machines with a GPU");
      if (plan.on(Effect::Metals))
        report.notes.push_back("--capture gl: metallic surfaces send their diffuse part to the lightmap captures (no "
                               "reflection in the rendered cube maps)");
      timer.done("GL capture scene");
    }
    lighting = bakeLightmap(scene, atlas, texels, glCapture ? *glCapture : *capture, ro);
    if (glCapture && !glCapture->failure().empty())
      return makeError(name + ": --capture gl: " + glCapture->failure());
    for (const std::string& n : lighting.notes) report.notes.push_back(n);
    report.passes = lighting.passes;
    report.rays = lighting.rays;
    report.work.lightSamples = lighting.lightSamples;
    for (const PassReport& p : lighting.passes) (p.pass == 1 ? report.work.emissiveRays : report.work.bounceRays) += p.rays;
    timer.done("radiosity");

    // Seams (docs/bake.md "Seams"): stitched in the float SH here and in the codes after the
    // encode, in the luma range of the lighting as baked, so that no other texel changes.
    std::optional<SeamSamples> seams;
    SeamSystems seamSystems;
    StitchedTexels stitched;
    LumaRangeOptions lumaRange;
    if (plan.seams.on) {
      const auto seamStart = std::chrono::steady_clock::now();
      seams = sampleSeams(scene, atlas);
      seamSystems = buildSeamSystems(*seams, lighting.valid);
      lumaRange.fixed = lightmapLumaRange(lighting, texels);
      stitchLightmapSeams(lighting, seamSystems, &stitched);
      SeamReport& sr = report.seams;
      sr.stitched = true;
      sr.edges = seams->edges;
      sr.instances = seams->instances;
      sr.creases = seams->creases;
      sr.pairs = seamSystems.pairs;
      sr.skippedPairs = seamSystems.skippedPairs;
      sr.texels = seamSystems.texels;
      sr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - seamStart).count();
      timer.done("seam stitch");
    }

    std::vector<std::vector<uint8_t>> shadowDf;
    if (plan.on(Effect::StaticShadow) && sunShadowMap()) {
      auto bakeDf = [&] {
        return bakeShadowDistanceField(scene, texels, dfo.mode == DistanceFieldOptions::Mode::Rays ? nullptr : &*shadowMap,
                                       capture.get(), dfo);
      };
      auto df = hooks.distanceField ? hooks.distanceField(bakeDf) : bakeDf();
      if (!df) return df.error();
      distanceField = std::move(*df);
      shadowDf = distanceField->pages;
      report.shadowEdgeTexels = distanceField->stats.edgeTexels;
      report.work.distanceFieldTexels = distanceField->stats.texels;
      format::StaticShadow record;
      describeStaticShadow(record, *shadowMap, dfo);
      out.dfRecord = record;
      out.bakedEffects |= format::kBakedStaticShadow;
      setMeta("staticShadow", std::string("baked: distance field ") + std::to_string(dfo.gridSamples) + "x" +
                                  std::to_string(dfo.gridSamples) + " samples on a " + fmt(dfo.squareSize) +
                                  " m square per texel, tested against a " + std::to_string(shadowMap->size) +
                                  "² shadow map" + (dfo.mode == DistanceFieldOptions::Mode::Rays ? " (reference mode: rays)" : ""));
      timer.done("distance field");
    }
    EncodedLightmap encoded = encodeLightmap(lighting, texels, shadowDf, lumaRange);
    report.maxLuma = encoded.maxLuma;
    report.clippedL0 = encoded.clippedL0;
    report.clippedL1 = encoded.clippedL1;
    if (seams) {
      timer.done("encode");
      const auto seamStart = std::chrono::steady_clock::now();
      // The pages as the bake without the stitch makes them (the same luma range): the
      // irradiance range gaps are measured against, and the "before" of the report.
      const std::vector<format::LightmapPage> before =
          unstitchedPages(levelPages(encoded), stitched, texels, encoded.maxLuma);
      const glm::vec3 range = decodedIrradianceRange(before, encoded.maxLuma, texels);
      const EncodedStitchStats st2 = stitchEncodedSeams(encoded, seamSystems, range);
      SeamReport& sr = report.seams;
      sr.codeMoves = st2.codeMoves + st2.decodedMoves;
      sr.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - seamStart).count();
      timer.doneAgain("seam stitch");
      // The measure: the same pairs decoded from the texels as baked and as stitched.
      const std::vector<format::LightmapPage> after = levelPages(encoded);
      sr.before = measureSeamDiscontinuity(*seams, before, encoded.maxLuma, range, lighting.valid);
      sr.after = measureSeamDiscontinuity(*seams, after, encoded.maxLuma, range, lighting.valid);
      for (size_t pg = 0; pg < stitched.size(); ++pg)
        for (const auto& [i, sh] : stitched[pg]) {
          TexelFootprint one;
          one.texel[0] = i;
          one.weight[0] = 1.0f;
          one.count = 1;
          const glm::vec3 n = texels.pages[pg].texels[i].normal == glm::vec3(0.0f) ? glm::vec3(0.0f, 1.0f, 0.0f)
                                                                                 : texels.pages[pg].texels[i].normal;
          const glm::vec3 change = glm::abs(decodedIrradianceAt(after[pg], one, encoded.maxLuma, n) -
                                            decodedIrradianceAt(before[pg], one, encoded.maxLuma, n));
          for (int c = 0; c < 3; ++c)
            if (range[c] > 0.0f) sr.maxTexelChange = std::max(sr.maxTexelChange, double(change[c] / range[c]));
        }
      timer.doneAgain("seam measure");
    }
    out.pages = levelPages(encoded);
    out.lightmapped = true;
    out.bakedEffects |= format::kBakedLightmap;
    out.lumaMax = encoded.maxLuma;
    out.texelsPerMeter = st.texelsPerMeter;
    out.bounceCount = lighting.passes.empty() ? 0u : uint32_t(lighting.passes.back().pass - 1);
    setMeta("lighting", "baked: " + std::to_string(lighting.passes.size()) + " passes, cube " +
                            std::to_string(st.cubeResolution) + ", " + std::to_string(report.validTexels) +
                            " valid texels, luma range " + fmt(encoded.maxLuma));
    std::string skipped;
    for (const std::string& n : lighting.notes) skipped += (skipped.empty() ? "" : "; ") + n;
    if (!skipped.empty()) setMeta("lightingNotes", skipped);
    timer.doneAgain("encode");
    if (!options.dumpDir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(options.dumpDir, ec);
      if (ec) return makeError(options.dumpDir + ": cannot create: " + ec.message());
      if (auto s = dump(options.dumpDir, lighting, texels, encoded); !s) return s.error();
    }
  }

  // The irradiance volume, captured with the final lighting (sky and emitters alone when
  // nothing was lightmapped), with a sun visibility per probe.
  std::optional<ProbeBake> probeBake;
  if (probes) {
    ProbeBakeOptions po;
    po.cubeResolution = st.cubeResolution;
    po.jitter = st.jitter;
    po.threads = st.threads;
    po.seed = st.seed;
    po.placement.defaultSpacing = st.probeSpacing;
    po.placement.probeBudget = size_t(st.probeBudget);
    po.placement.spacingOverride = options.probeSpacing;
    po.placement.everythingProbeLit = options.effect(Effect::Lightmap) == EffectMode::Off;
    po.placement.wholeSceneVolume = plan[Effect::Probes].forced;
    if (options.progress)
      po.progress = [&](size_t done, size_t all) { options.progress("probes", all ? double(done) / double(all) : 1.0); };
    if (hooks.stageStarts) hooks.stageStarts("probes");
    SunVisibilityFn sunVisible;  // empty: one ray per probe (no sun: no shadow at all)
    if (sunShadowMap()) sunVisible = [&shadowMap](const glm::vec3& p) { return shadowMap->lit(p); };
    auto pb = bakeProbes(scene, *capture, finalRadiance(scene, atlas, lighting), sunVisible, po);
    if (!pb) return makeError(name + ": " + pb.message());
    for (const std::string& n : pb->notes) report.notes.push_back(n);
    for (const std::string& w : pb->warnings) report.warnings.push_back(name + ": " + w);
    report.probes = pb->probes;
    report.invalidProbes = pb->invalidProbes;
    report.movedProbes = pb->movedProbes;
    report.rays += pb->rays;
    report.work.probes = pb->probes;
    report.work.probeRays = pb->rays;
    ProbeEncodeStats probeStats;
    out.probeGrids = makeProbeGrids(*pb, &probeStats);
    if (!probeStats.warning().empty()) report.warnings.push_back(name + ": " + probeStats.warning());
    if (!out.probeGrids.empty()) {
      out.bakedEffects |= format::kBakedProbes;
      setMeta("probes", "baked: " + std::to_string(pb->probes) + " probes in " + std::to_string(out.probeGrids.size()) +
                            " grid(s), " + std::to_string(pb->invalidProbes) + " invalid, static shadow " +
                            (shadowMap ? "from the sun's shadow map" : sun ? "by a ray to the sun" : ": no sun"));
    } else {
      setMeta("probes", "not baked: no probe volume");
    }
    probeBake = std::move(*pb);
    timer.done("probes");
  } else {
    report.notes.push_back("probes: skipped, " + plan[Effect::Probes].reason);
    setMeta("probes", "not baked: " + plan[Effect::Probes].reason);
  }
  if (!out.dfRecord && sun)
    setMeta("staticShadow", "not baked: " + plan[Effect::StaticShadow].reason);

  if (!options.dumpDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.dumpDir, ec);
    if (ec) return makeError(options.dumpDir + ": cannot create: " + ec.message());
    if (probeBake)
      if (auto s = writeProbesCsv(options.dumpDir + "/probes.csv", *probeBake); !s) return s.error();
    if (distanceField)
      if (auto s = writeShadowDfPngs(options.dumpDir, *distanceField); !s) return s.error();
    if (shadowMap)
      if (auto s = writeShadowMapPng(options.dumpDir + "/shadowmap.png", *shadowMap); !s) return s.error();
    timer.done("dump");
  }
  if (detail) {
    detail->atlas = atlas;
    detail->texels = std::move(texels);
    detail->lighting = std::move(lighting);
    detail->distanceField = std::move(distanceField);
    detail->probeGrids = out.probeGrids;
  }
  return out;
}

pack::PackOptions packOptionsFor(const BakeOptions& options, const BakePlan& plan, format::Target target) {
  pack::PackOptions po = options.pack;
  po.target = target;
  po.threads = options.threads;
  po.environment = plan.on(Effect::Environment);
  po.skin = plan.on(Effect::Skin);
  return po;
}

// Packs `target` and adds the baked lighting: the level bakeLevel() returns.
Result<format::Level> assemble(const Scene& scene, const BakeOptions& options, const BakePlan& plan,
                               format::Target target, const BakedLighting& lit, BakeReport& report) {
  StageTimer timer(report);
  std::vector<uint32_t> levelInstanceOf;
  auto packed = pack::packScene(scene, packOptionsFor(options, plan, target), &levelInstanceOf);
  if (!packed) return packed.error();
  format::Level level = std::move(*packed);
  timer.done("pack");
  report.work.skinRecords = level.skins.size();
  if (level.hasEnvironment) report.work.environmentTexels = level.environment.rgba.size() / 4;
  for (const AtlasEntry& e : lit.atlas.entries) {
    uint32_t li = levelInstanceOf[size_t(e.instance)];
    if (li == format::kNone) continue;
    format::Instance& inst = level.instances[li];
    inst.lighting = format::InstanceLighting::Lightmapped;
    inst.lightmapPage = uint32_t(e.page);
    inst.lightmapScaleOffset = {e.scale.x, e.scale.y, e.offset.x, e.offset.y};
  }
  if (!lit.lightmapped)
    for (format::Instance& inst : level.instances)
      if (inst.lighting == format::InstanceLighting::Lightmapped) inst.lighting = format::InstanceLighting::ProbeLitStatic;
  level.lightmapPages = lit.pages;
  if (lit.dfRecord) {
    format::StaticShadow record = *lit.dfRecord;
    record.sunColor = level.staticShadow.sunColor;
    record.sunIntensity = level.staticShadow.sunIntensity;
    record.dynamicShadowDistance = level.staticShadow.dynamicShadowDistance;
    level.staticShadow = record;
    level.hasStaticShadow = true;
  }
  level.probeGrids = lit.probeGrids;
  level.meta.bakedEffects |= lit.bakedEffects;
  if (plan.on(Effect::Skin) && !level.skins.empty()) level.meta.bakedEffects |= format::kBakedSkin;
  if (lit.lightmapped) {
    level.meta.lumaMin = 0.0f;
    level.meta.lumaMax = lit.lumaMax;
    level.meta.texelsPerMeter = lit.texelsPerMeter;
    level.meta.bounceCount = lit.bounceCount;
  }
  for (const auto& [k, v] : lit.meta) setMeta(level.meta.entries, k, v);
  setMeta(level.meta.entries, "plan", plan.json(0));
  return level;
}

void mergeReport(BakeReport& into, const BakeReport& lighting) {
  std::vector<BakeStage> packStages = std::move(into.stages);
  BakeWork packWork = into.work;
  into = lighting;
  into.stages.insert(into.stages.begin(), packStages.begin(), packStages.end());
  into.work.skinRecords = packWork.skinRecords;
  into.work.environmentTexels = packWork.environmentTexels;
}

}  // namespace

Result<format::Level> bakeLevel(const Scene& scene, const BakeOptions& options, BakeReport& report,
                                BakeDetail* detail) {
  BakeOptions one = options;
  one.targets.clear();
  std::vector<BakeReport> reports;
  auto levels = bakeLevels(scene, one, {options.pack.target}, reports, detail);
  if (!reports.empty()) report = std::move(reports.front());
  if (!levels) return levels.error();
  return std::move(levels->front());
}

Result<std::vector<format::Level>> bakeLevels(const Scene& scene, const BakeOptions& options,
                                              const std::vector<format::Target>& targets,
                                              std::vector<BakeReport>& reports, BakeDetail* detail,
                                              const BakeHooks* hooks) {
  const BakeHooks none;
  const BakeHooks& hook = hooks ? *hooks : none;
  const auto start = std::chrono::steady_clock::now();
  reports.assign(targets.size(), BakeReport{});
  if (targets.empty()) return makeError(sceneName(scene) + ": no target to bake for");
  auto plan = planBake(scene, options);
  if (!plan) return plan.error();
  std::vector<BakedLighting> bakes;
  std::vector<size_t> bakeOf(targets.size()), ownerOf;  // target -> bake, bake -> the target that made it
  std::vector<format::Level> levels;
  for (size_t t = 0; t < targets.size(); ++t) {
    auto atlas = layoutAtlas(scene, *plan, targets[t]);
    if (!atlas) return atlas.error();
    size_t found = bakes.size();
    for (size_t b = 0; b < bakes.size(); ++b)
      if (sameAtlas(bakes[b].atlas, *atlas)) found = b;
    if (found == bakes.size()) {
      auto lit = bakeLighting(scene, *plan, options, std::move(*atlas), bakes.empty() ? detail : nullptr, hook);
      if (!lit) return lit.error();
      bakes.push_back(std::move(*lit));
      ownerOf.push_back(t);
    } else {
      reports[t].sharedLighting = true;
    }
    bakeOf[t] = found;
  }
  if (hook.stageStarts) hook.stageStarts("pack");
  for (size_t t = 0; t < targets.size(); ++t) {
    BakeReport& r = reports[t];
    const bool shared = r.sharedLighting;
    auto level = assemble(scene, options, *plan, targets[t], bakes[bakeOf[t]], r);
    if (!level) return level.error();
    mergeReport(r, bakes[bakeOf[t]].report);
    r.plan = *plan;
    r.sharedLighting = shared;
    if (shared) {
      r.notes.push_back(std::string("lighting: shared with the ") + format::targetName(targets[ownerOf[bakeOf[t]]]) +
                        " bake (same atlas)");
      r.work = BakeWork{};  // nothing was traced for this target
      r.work.skinRecords = level->skins.size();
      r.work.environmentTexels = level->hasEnvironment ? level->environment.rgba.size() / 4 : 0;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    levels.push_back(std::move(*level));
  }
  return levels;
}

}  // namespace glim::cook
