#include "cooker/plan/bake_plan.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <glm/glm.hpp>

#include "cooker/plan/option_table.h"
#include "cooker/seams/seam_edges.h"

namespace glim::cook {

namespace {

// docs/bake.md "Quality presets" is this table in words; change both together.
// Measured in docs/performance.md and docs/accuracy-vs-time.md.
constexpr QualityPreset kPresets[] = {
    // docs/accuracy-vs-time.md "The presets": draft and default trace a quarter of the rays in the
    // reflected-light passes and extrapolate the bounces' tail (same error as the old draft in 49 %
    // of the rays; the old default's error +5 % in 35 %); high keeps every ray.
    {BakeQuality::Draft, 16, CaptureSampler::Hemisphere, 2, 0.05f, 1e-3, true, 0.25, false, 4096},
    {BakeQuality::Default, 32, CaptureSampler::Hemisphere, 2, 0.05f, 1e-3, true, 0.25, false, 8192},
    {BakeQuality::High, 64, CaptureSampler::Hemisphere, 2, 0.02f, 1e-4, true, 1.0, true, 8192},
};

constexpr const char* kEffectNames[kEffectCount] = {
    "emissive-pass", "direct-light", "bounces", "metals", "lightmap",
    "static-shadow", "probes", "skin", "environment", "dynamic-shadow",
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f %%", v * 100.0);
  return b;
}

std::string count(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

const char* skyTypeName(SkyType t) {
  switch (t) {
    case SkyType::None: return "none";
    case SkyType::Constant: return "constant";
    case SkyType::Gradient: return "gradient";
    case SkyType::Image: return "image";
  }
  return "?";
}

float luma(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

// Materials the instance's primitives use (by index; -1 = the default material, skipped).
template <typename F>
void forEachMaterial(const Scene& scene, const Instance& inst, F&& f) {
  if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) return;
  for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
    if (p.material >= 0 && size_t(p.material) < scene.materials.size()) f(size_t(p.material), p);
}

}  // namespace

const char* effectName(Effect e) { return kEffectNames[size_t(e)]; }

std::optional<Effect> parseEffect(const std::string& name) {
  for (size_t i = 0; i < kEffectCount; ++i)
    if (name == kEffectNames[i]) return Effect(i);
  return std::nullopt;
}

const char* unwrapModeName(UnwrapMode m) {
  return m == UnwrapMode::Always ? "always" : m == UnwrapMode::Never ? "never" : "auto";
}

const char* qualityName(BakeQuality q) {
  return q == BakeQuality::Draft ? "draft" : q == BakeQuality::High ? "high" : "default";
}

const QualityPreset& qualityPreset(BakeQuality q) {
  for (const QualityPreset& p : kPresets)
    if (p.quality == q) return p;
  return kPresets[1];
}

BakeSettings resolveSettings(const BakeOptions& o, const Scene* scene) {
  const QualityPreset& p = qualityPreset(o.quality);
  BakeSettings s;
  s.quality = o.quality;
  s.cubeResolution = o.cubeResolution > 0 ? o.cubeResolution : p.cubeResolution;
  s.capture = o.capture;
  // The GL capture renders cube texels at their centres: the cube sampler, never jittered
  // (checkBakeOptions refuses the hemisphere's options with it).
  s.sampler = o.capture == CaptureBackend::Gl ? CaptureSampler::Cube : o.sampler.value_or(p.sampler);
  // The cube sampler's cubes are turned to each texel's normal with a seeded twist unless told
  // otherwise (docs/bake.md "Cube frames": the horizon on texel edges, aliasing as noise).
  s.cubeFrame = s.sampler == CaptureSampler::Cube ? o.cubeFrame.value_or(CubeFrame::Twisted) : CubeFrame::World;
  s.hemisphereSamples = o.hemisphereSamples;
  if (s.sampler == CaptureSampler::Hemisphere) {
    const int rows = s.hemisphereSamples > 0 ? std::max(1, int(std::lround(std::sqrt(s.hemisphereSamples / 3.0))))
                                             : s.cubeResolution;
    s.raysPerPoint = 3 * rows * rows;
  } else {
    s.raysPerPoint = 3 * s.cubeResolution * s.cubeResolution;  // the faces above a plane
  }
  s.interpolationPasses = o.interpolationPasses >= 0 ? o.interpolationPasses : p.interpolationPasses;
  s.interpolationThreshold = o.interpolationThreshold >= 0.0f ? o.interpolationThreshold : p.interpolationThreshold;
  s.oneSidedInterpolation = o.oneSidedInterpolation;
  s.linearInterpolation = o.linearInterpolation;
  s.adaptiveRays = o.adaptiveRays;
  s.adaptiveTolerance = o.adaptiveTolerance >= 0.0f ? o.adaptiveTolerance : 0.01f;
  s.bounces = o.bounces;
  s.autoEpsilon = o.autoEpsilon > 0.0 ? o.autoEpsilon : p.autoEpsilon;
  s.bounceExtrapolation = o.bounceExtrapolation.value_or(p.bounceExtrapolation);
  s.laterPassRays = o.laterPassRays > 0.0 ? o.laterPassRays : p.laterPassRays;
  s.jitter = p.jitter && o.capture != CaptureBackend::Gl;
  // The density: given, else what prepareLightmaps chose (lightmap_policy.h), else the scene's,
  // else 4 texels/m for a scene that never went through prepareLightmaps.
  if (o.texelsPerMeter > 0.0f) {
    s.texelsPerMeter = o.texelsPerMeter;
    s.densitySource = "--texels-per-meter";
  } else if (scene && scene->lightmapDensity) {
    s.texelsPerMeter = scene->lightmapDensity->texelsPerMeter;
    s.densitySource = scene->lightmapDensity->source;
    s.lightmapBudget = scene->lightmapDensity->budget;
  } else if (scene && scene->texelsPerMeter) {
    s.texelsPerMeter = *scene->texelsPerMeter;
    s.densitySource = "extras.glim.texelsPerMeter";
  } else {
    s.texelsPerMeter = 4.0f;
    s.densitySource = "the fallback for a scene without prepareLightmaps";
  }
  s.shadowMapResolution = o.shadowMapResolution > 0 ? o.shadowMapResolution : p.shadowMapResolution;
  s.staticShadowRays = o.staticShadowRays;
  s.probeSpacing = o.probeSpacing > 0.0f ? o.probeSpacing : 0.0f;
  s.probeSpacingForced = o.probeSpacing > 0.0f;
  s.probeBudget = o.probeBudget > 0 ? o.probeBudget : 4096;
  s.seed = o.seed;
  s.unwrap = o.unwrap;
  s.lightmapMinTexels = o.lightmapMinTexels >= 0.0 ? o.lightmapMinTexels : 16.0;
  s.lightmapMinWidth = o.lightmapMinWidth >= 0.0 ? o.lightmapMinWidth : 1.0;
  s.seamStitch = o.seamStitch;
  s.threads = o.threads;
  return s;
}

Result<BakePlan> planBake(const Scene& scene, const BakeOptions& options) {
  const std::string name = sceneName(scene);
  if (Status st = validateBakeOptions(options); !st) return makeError(name + ": " + st.message());
  if (options.lightmapBudget > 0.0 && !(scene.lightmapDensity && scene.lightmapDensity->budget == options.lightmapBudget))
    return makeError(name + ": --lightmap-budget " + std::to_string(std::llround(options.lightmapBudget)) +
                     ": the density for a budget is searched by prepareLightmaps (cooker/plan/lightmap_policy.h), "
                     "which this scene has not been through with it" +
                     (scene.lightmapDensity && scene.lightmapDensity->budget > 0.0
                          ? " (it was prepared for " + std::to_string(std::llround(scene.lightmapDensity->budget)) + ")"
                          : std::string()));
  BakePlan plan;
  plan.settings = resolveSettings(options, &scene);
  plan.sky = scene.sky.source;
  plan.sun = options.sun.empty() ? "" : "--sun " + options.sun;
  for (size_t i = 0; i < kEffectCount; ++i) plan.effects[i].effect = Effect(i);

  auto mode = [&](Effect e) { return options.effect(e); };
  auto decide = [&](Effect e, bool on, const std::string& reason) {
    EffectDecision& d = plan[e];
    d.on = on;
    d.reason = reason;
  };
  // Applies a forced mode after the scene's decision; `cannot` is why forcing it on is
  // impossible ("" = possible).
  auto force = [&](Effect e, const std::string& cannot, const std::string& onMeans) -> Status {
    EffectDecision& d = plan[e];
    const EffectMode m = mode(e);
    if (m == EffectMode::Auto) return {};
    const std::string flag = std::string("--effect ") + effectName(e) + (m == EffectMode::On ? "=on" : "=off");
    if (m == EffectMode::On && !d.on) {
      if (!cannot.empty()) return makeError(name + ": " + flag + ": " + cannot);
      d.on = true;
      d.forced = true;
      d.reason = "forced on (" + flag + "): " + onMeans + "; the scene alone would not call for it (" + d.reason + ")";
    } else if (m == EffectMode::Off && d.on) {
      d.on = false;
      d.forced = true;
      d.reason = "forced off (" + flag + "); the scene calls for it (" + d.reason + ")";
    } else {
      d.forced = true;
      d.reason += " (" + flag + " agrees)";
    }
    return {};
  };

  // Materials and instances.
  std::vector<uint8_t> emissiveMat(scene.materials.size(), 0), metalMat(scene.materials.size(), 0),
      skinMat(scene.materials.size(), 0), reflectiveMat(scene.materials.size(), 0);
  double albedoArea = 0.0, area = 0.0;
  plan.instances.resize(scene.instances.size());
  const bool lightmapOff = mode(Effect::Lightmap) == EffectMode::Off;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    InstancePlan& ip = plan.instances[i];
    ip.name = inst.name.empty() ? "instance " + std::to_string(i) : inst.name;
    const bool validMesh = inst.mesh >= 0 && size_t(inst.mesh) < scene.meshes.size();
    if (!validMesh) {
      ip.reason = "no mesh";
    } else if (inst.dynamic) {
      ip.reason = "dynamic (extras.glim.dynamic): lit by the probes at run time, invisible to the bake";
      ++plan.dynamicInstances;
    } else if (!inst.lightmapped) {
      // prepareLightmaps (lightmap_policy.h) says why; a scene it has not seen, by its UVs alone.
      ip.reason = !inst.lightmapReason.empty()
                      ? inst.lightmapReason
                      : "static without lightmap UVs (TEXCOORD_1) on every primitive: lit by the probes";
      ++plan.probeLitInstances;
    } else if (lightmapOff) {
      ip.reason = "static with lightmap UVs, but the lightmap is forced off (--effect lightmap=off): lit by the probes";
      ++plan.probeLitInstances;
    } else {
      ip.lightmapped = true;
      ip.reason = !inst.lightmapReason.empty() ? inst.lightmapReason : "static with lightmap UVs (TEXCOORD_1): lightmapped";
      ++plan.lightmappedInstances;
    }
    forEachMaterial(scene, inst, [&](size_t m, const Primitive& p) {
      const Material& mat = scene.materials[m];
      if (mat.skin) skinMat[m] = 1;
      if (!inst.dynamic && glm::any(glm::greaterThan(mat.emissive, glm::vec3(0.0f)))) emissiveMat[m] = 1;
      if (!inst.dynamic && mat.metallicFactor > 0.5f) metalMat[m] = 1;
      if (mat.metallicFactor > 0.5f || mat.roughnessFactor < 0.4f) reflectiveMat[m] = 1;
      if (!ip.lightmapped) return;
      const glm::mat3 m3(inst.transform);
      const float a = luma(glm::vec3(mat.baseColorFactor));
      for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 e1 = m3 * (p.positions[p.indices[t + 1]] - p.positions[p.indices[t]]);
        const glm::vec3 e2 = m3 * (p.positions[p.indices[t + 2]] - p.positions[p.indices[t]]);
        const double ta = 0.5 * double(glm::length(glm::cross(e1, e2)));
        area += ta;
        albedoArea += ta * double(a);
      }
    });
  }
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    plan.emissiveMaterials += emissiveMat[m];
    plan.metallicMaterials += metalMat[m];
    plan.skinMaterials += skinMat[m];
  }
  size_t reflective = 0;
  for (uint8_t r : reflectiveMat) reflective += r;
  plan.meanAlbedo = area > 0.0 ? float(albedoArea / area) : 0.0f;
  size_t points = 0, spots = 0;
  for (const PunctualLight& l : scene.lights) {
    if (l.type == PunctualType::Point) ++points;
    if (l.type == PunctualType::Spot) ++spots;
  }
  const PunctualLight* sun = scene.sun();

  // Lightmap.
  size_t generated = 0;
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (plan.instances[i].lightmapped && scene.meshes[size_t(scene.instances[i].mesh)].lightmapGrid) ++generated;
  if (plan.lightmappedInstances > 0)
    decide(Effect::Lightmap, true, count(plan.lightmappedInstances, "static instance has", "static instances have") +
                                        " lightmap UVs (TEXCOORD_1" +
                                        (generated ? ", generated for " + std::to_string(generated) : std::string()) + ")");
  else
    decide(Effect::Lightmap, false, lightmapOff ? "every instance is lit by the probes"
                                                : "nothing is lightmapped: no static instance has lightmap UVs (TEXCOORD_1) on every primitive");
  if (Status s = force(Effect::Lightmap, "no static instance has lightmap UVs (TEXCOORD_1) to bake into", ""); !s)
    return s.error();
  const bool lightmap = plan.on(Effect::Lightmap);

  // Seam stitch (docs/bake.md "Seams"): the lightmapped meshes' smooth UV seams.
  if (lightmap) {
    std::map<int, MeshSeams> byMesh;
    for (size_t i = 0; i < scene.instances.size(); ++i) {
      if (!plan.instances[i].lightmapped) continue;
      const int mesh = scene.instances[i].mesh;
      auto it = byMesh.find(mesh);
      if (it == byMesh.end()) it = byMesh.emplace(mesh, findMeshSeams(scene.meshes[size_t(mesh)])).first;
      plan.seams.edges += it->second.edges.size();
      plan.seams.instances += !it->second.edges.empty();
      plan.seams.creases += it->second.creases;
    }
    SeamPlan& sp = plan.seams;
    const std::string found = count(sp.edges, "seam edge", "seam edges") + " in " +
                              count(sp.instances, "lightmapped instance", "lightmapped instances");
    const std::string creases = sp.creases ? " (" + count(sp.creases, "seam on a hard edge is", "seams on hard edges are") +
                                                 " left alone)"
                                           : std::string();
    if (sp.edges == 0) {
      sp.reason = "no seams: no lightmapped mesh has a TEXCOORD_1 seam between smooth-shaded triangles" + creases;
    } else if (!plan.settings.seamStitch) {
      sp.forced = true;
      sp.reason = "forced off (--seam-stitch off): " + found + " keep the texels baked on either side" + creases;
    } else {
      sp.on = true;
      sp.reason = found + ": their texels are stitched after the radiosity, before and after the encode" + creases;
    }
  }

  // Pass 1: what emits.
  {
    std::vector<std::string> what;
    if (scene.sky.type != SkyType::None)
      what.push_back(std::string("the sky (") + skyTypeName(scene.sky.type) +
                     (scene.sky.source.empty() ? std::string() : ", " + scene.sky.source) + ")");
    if (plan.emissiveMaterials) what.push_back(count(plan.emissiveMaterials, "emissive material", "emissive materials"));
    if (!scene.shapeLights.empty()) what.push_back(count(scene.shapeLights.size(), "light shape", "light shapes"));
    std::string list;
    for (size_t i = 0; i < what.size(); ++i) list += (i ? ", " : "") + what[i];
    if (!lightmap)
      decide(Effect::EmissivePass, false, "nothing is lightmapped (the probes see " +
                                              (list.empty() ? std::string("no emitter") : list) + " directly)");
    else if (what.empty())
      decide(Effect::EmissivePass, false, "nothing emits: no sky, emissive material or light shape");
    else
      decide(Effect::EmissivePass, true, "emitters: " + list + "; pass 1 captures them");
    if (Status s = force(Effect::EmissivePass, lightmap ? "" : "nothing is lightmapped",
                         "pass 1 is captured and sees no emitter");
        !s)
      return s.error();
  }
  // Analytic lights.
  {
    std::vector<std::string> what;
    if (sun) what.push_back("the sun '" + sun->name + "' (its bounce; the runtime adds its direct light)");
    if (points + spots) what.push_back(count(points + spots, "point/spot light", "point/spot lights") + " (direct, with shadow rays)");
    std::string list;
    for (size_t i = 0; i < what.size(); ++i) list += (i ? ", " : "") + what[i];
    if (!lightmap) decide(Effect::DirectLight, false, "nothing is lightmapped");
    else if (what.empty()) decide(Effect::DirectLight, false, "no directional, point or spot light");
    else decide(Effect::DirectLight, true, list);
    if (Status s = force(Effect::DirectLight, lightmap ? "" : "nothing is lightmapped", "shadow rays to no light"); !s)
      return s.error();
  }
  // Further bounces.
  {
    const BakeSettings& st = plan.settings;
    const bool light = plan.on(Effect::EmissivePass) || plan.on(Effect::DirectLight);
    const double a = plan.meanAlbedo;
    std::string estimate;
    if (a >= 1.0) {
      estimate = "mean albedo " + num(std::round(a * 1000.0) / 1000.0) +
                 ": a bounce loses light only where rays escape to the sky; " +
                 (st.bounces < 0 ? "auto stops when a pass adds less than " + num(st.autoEpsilon) + " of the total (at most " +
                                       std::to_string(st.maxPasses) + " passes)"
                                 : count(size_t(st.bounces), "bounce", "bounces") + " asked");
    } else if (a > 0.0) {
      // Each bounce carries at most a x closure of the previous; with closure 1 the k-th
      // bounce's share of the total is a^k (1 - a) / (1 - a^(k+1)).
      int k = 1;
      while (k < st.maxPasses && std::pow(a, k) * (1.0 - a) / (1.0 - std::pow(a, k + 1)) >= st.autoEpsilon) ++k;
      estimate = "mean albedo " + num(std::round(a * 1000.0) / 1000.0) + ": each bounce carries at most " + pct(a) +
                 " of the previous one's light (less where rays escape to the sky)";
      if (st.bounces < 0)
        estimate += "; auto stops when a pass adds less than " + num(st.autoEpsilon) + " of the total, after at most " +
                    std::to_string(k) + " bounces in a closed room";
      else
        estimate += "; " + count(size_t(st.bounces), "bounce", "bounces") + " asked";
    }
    if (!lightmap) decide(Effect::Bounces, false, "nothing is lightmapped");
    else if (st.bounces == 0) decide(Effect::Bounces, false, "--bounces 0");
    else if (!light) decide(Effect::Bounces, false, "no light to bounce");
    else if (!(a > 0.0)) decide(Effect::Bounces, false, "the lightmapped surfaces are black (albedo 0): nothing bounces");
    else decide(Effect::Bounces, true, estimate);
    if (Status s = force(Effect::Bounces,
                         !lightmap ? "nothing is lightmapped" : st.bounces == 0 ? "--bounces 0 asks for none" : "",
                         "the bounces run and carry no light");
        !s)
      return s.error();
  }
  // Metals.
  if (plan.metallicMaterials > 0)
    decide(Effect::Metals, true, count(plan.metallicMaterials, "metallic material", "metallic materials") +
                                     " in the static content: each pass captures prefiltered environments on a 1 m grid "
                                     "over every metallic instance, and the next pass's rays see the metals' specular "
                                     "reflection of them (glossy dielectrics stay diffuse)");
  else
    decide(Effect::Metals, false, "no metallic material (metallicFactor > 0.5) in the static content");
  // Static shadow.
  if (!sun) decide(Effect::StaticShadow, false, "the scene has no directional light");
  else if (!lightmap) decide(Effect::StaticShadow, false, "nothing is lightmapped to receive it (the probes take the sun's shadow from the shadow map)");
  else
    decide(Effect::StaticShadow, true,
           "the sun '" + sun->name + "' and " + count(plan.lightmappedInstances, "lightmapped receiver", "lightmapped receivers") +
               ": a " + std::to_string(plan.settings.shadowMapResolution) + "² shadow map and the distance field");
  if (Status s = force(Effect::StaticShadow,
                       !sun ? "the scene has no directional light" : !lightmap ? "nothing is lightmapped to receive it" : "",
                       "");
      !s)
    return s.error();
  // Probes.
  {
    std::string content;
    if (plan.dynamicInstances) content = count(plan.dynamicInstances, "dynamic instance", "dynamic instances");
    if (plan.probeLitInstances)
      content += (content.empty() ? "" : " and ") + count(plan.probeLitInstances, "probe-lit static instance", "probe-lit static instances");
    if (!scene.probeVolumes.empty())
      decide(Effect::Probes, true, count(scene.probeVolumes.size(), "probe volume is", "probe volumes are") +
                                       " given in extras.glim.probes" + (content.empty() ? "" : " for " + content) +
                                       (plan.settings.probeSpacingForced
                                            ? ", spacing " + num(plan.settings.probeSpacing) + " m (--probe-spacing)"
                                            : std::string()));
    else if (!content.empty())
      decide(Effect::Probes, true, content + ": a default volume around them, " +
                                       (plan.settings.probeSpacingForced
                                            ? "spacing " + num(plan.settings.probeSpacing) + " m (--probe-spacing)"
                                            : "spaced by its size for at most " + std::to_string(plan.settings.probeBudget) +
                                                  " probes"));
    else
      decide(Effect::Probes, false, "no probe volume given and no dynamic or probe-lit static content");
    bool hasGeometry = false;
    for (const Instance& inst : scene.instances) hasGeometry |= inst.mesh >= 0;
    if (Status s = force(Effect::Probes, hasGeometry ? "" : "the scene has no geometry to place a volume around",
                         "a default volume around the whole scene");
        !s)
      return s.error();
  }
  // Skin.
  if (plan.skinMaterials)
    decide(Effect::Skin, true, count(plan.skinMaterials, "skin material", "skin materials") +
                                   " (extras.glim.skin): SKIN records, the LUT and the curvature attribute");
  else
    decide(Effect::Skin, false, "no skin material (extras.glim.skin)");
  if (Status s = force(Effect::Skin, "no material is skin (extras.glim.skin)", ""); !s) return s.error();
  // Environment.
  if (scene.sky.type != SkyType::None)
    decide(Effect::Environment, true, std::string("a ") + skyTypeName(scene.sky.type) + " sky: the backdrop" +
                                          (reflective ? " and image-based specular for " +
                                                            count(reflective, "metallic or glossy material", "metallic or glossy materials")
                                                      : std::string(" (no metallic or glossy material)")));
  else
    decide(Effect::Environment, false, std::string("the scene has no sky to prefilter") +
                                           (reflective ? " (" + count(reflective, "metallic or glossy material reflects", "metallic or glossy materials reflect") +
                                                             " no sky)"
                                                       : ""));
  if (Status s = force(Effect::Environment, "the scene has no sky to prefilter", ""); !s) return s.error();
  // Dynamic shadow permutations (decided, not forceable: the runtime's tier chooses among them).
  if (!sun) decide(Effect::DynamicShadow, false, "no sun: no shadow map at run time");
  else if (!plan.dynamicInstances)
    decide(Effect::DynamicShadow, false, "no dynamic object: the static shadow covers every caster (the runtime may "
                                         "still refine near shadows with a shadow map where its tier allows)");
  else
    decide(Effect::DynamicShadow, true, count(plan.dynamicInstances, "dynamic instance casts", "dynamic instances cast") +
                                            " a shadow from the sun: the ESM/hard tiers' shadow-map permutations");
  return plan;
}

std::vector<std::string> BakePlan::lines() const {
  std::vector<std::string> out;
  for (const EffectDecision& d : effects)
    out.push_back(std::string(effectName(d.effect)) + ": " + (d.on ? "on" : "off") + (d.forced ? " (forced)" : "") +
                  " - " + d.reason);
  if (on(Effect::Lightmap))
    out.push_back(std::string("seam-stitch: ") + (seams.on ? "on" : "off") + (seams.forced ? " (forced)" : "") + " - " +
                  seams.reason);
  return out;
}

std::string BakePlan::json(int indent) const {
  const std::string nl = indent > 0 ? "\n" : "";
  auto pad = [&](int level) { return std::string(size_t(indent * level), ' '); };
  const std::string sp = indent > 0 ? " " : "";
  const BakeSettings& s = settings;
  std::string o = "{" + nl;
  o += pad(1) + "\"version\":" + sp + "1," + nl;
  o += pad(1) + "\"settings\":" + sp + "{" + nl;
  std::vector<std::pair<std::string, std::string>> kv = {
      {"quality", jsonString(qualityName(s.quality))},
      {"cubeResolution", std::to_string(s.cubeResolution)},
      {"sampler", jsonString(s.sampler == CaptureSampler::Cube ? "cube" : "hemisphere")},
      {"raysPerPoint", std::to_string(s.raysPerPoint)},
      {"interpolation", std::to_string(s.interpolationPasses)},
      {"interpolationThreshold", num(s.interpolationThreshold)},
      {"oneSidedInterpolation", s.oneSidedInterpolation ? "true" : "false"},
      {"linearInterpolation", s.linearInterpolation ? "true" : "false"},
      {"adaptiveRays", s.adaptiveRays ? "true" : "false"},
      {"bounces", s.bounces < 0 ? jsonString("auto") : std::to_string(s.bounces)},
      {"bounceEpsilon", num(s.autoEpsilon)},
      {"jitter", s.jitter ? "true" : "false"},
      {"texelsPerMeter", num(s.texelsPerMeter)},
      {"shadowMapResolution", std::to_string(s.shadowMapResolution)},
      {"staticShadow", jsonString(s.staticShadowRays ? "rays" : "map")},
      {"probeSpacing", s.probeSpacing > 0.0f ? num(s.probeSpacing) : jsonString("auto")},
  };
  {  // where the density came from, after it
    auto at = kv.begin();
    while (at != kv.end() && at->first != "texelsPerMeter") ++at;
    if (at != kv.end()) ++at;
    if (s.lightmapBudget > 0.0) at = kv.insert(at, {"lightmapBudget", std::to_string(std::llround(s.lightmapBudget))});
    if (!s.densitySource.empty()) kv.insert(at, {"density", jsonString(s.densitySource)});
  }
  if (s.probeBudget != 4096) kv.emplace_back("probeBudget", std::to_string(s.probeBudget));
  if (s.seed != 1) kv.emplace_back("seed", std::to_string(s.seed));
  if (!sky.empty()) kv.emplace_back("sky", jsonString(sky));
  if (!sun.empty()) kv.emplace_back("sun", jsonString(sun));
  // Only when on, so that a plan without them is the same bytes as before they existed.
  if (s.bounceExtrapolation) kv.insert(kv.begin() + 10, {"bounceExtrapolation", "true"});
  if (s.laterPassRays < 1.0) kv.insert(kv.begin() + 10 + (s.bounceExtrapolation ? 1 : 0), {"laterPassRays", num(s.laterPassRays)});
  if (s.capture == CaptureBackend::Gl) kv.insert(kv.begin() + 3, {"capture", jsonString("gl")});
  if (s.sampler == CaptureSampler::Cube) {  // after the sampler; hemisphere plans keep their bytes
    auto at = kv.begin();
    while (at != kv.end() && at->first != "sampler") ++at;
    kv.insert(at == kv.end() ? at : at + 1, {"cubeFrame", jsonString(cubeFrameName(s.cubeFrame))});
  }
  if (s.unwrap != UnwrapMode::Auto) kv.emplace_back("unwrap", jsonString(unwrapModeName(s.unwrap)));
  if (s.lightmapMinTexels != 16.0) kv.emplace_back("lightmapMinTexels", num(s.lightmapMinTexels));
  if (s.lightmapMinWidth != 1.0) kv.emplace_back("lightmapMinWidth", num(s.lightmapMinWidth));
  for (size_t i = 0; i < kv.size(); ++i)
    o += pad(2) + jsonString(kv[i].first) + ":" + sp + kv[i].second + (i + 1 < kv.size() ? "," : "") + nl;
  o += pad(1) + "}," + nl;
  o += pad(1) + "\"effects\":" + sp + "{" + nl;
  for (size_t i = 0; i < effects.size(); ++i) {
    const EffectDecision& d = effects[i];
    o += pad(2) + jsonString(effectName(d.effect)) + ":" + sp + "{\"on\":" + sp + (d.on ? "true" : "false") + "," + sp +
         "\"forced\":" + sp + (d.forced ? "true" : "false") + "," + sp + "\"reason\":" + sp + jsonString(d.reason) + "}" +
         (i + 1 < effects.size() ? "," : "") + nl;
  }
  o += pad(1) + "}," + nl;
  // Only where there are seams, so that a plan without them is the same bytes as before.
  if (seams.edges > 0)
    o += pad(1) + "\"seamStitch\":" + sp + "{\"on\":" + sp + (seams.on ? "true" : "false") + "," + sp + "\"forced\":" + sp +
         (seams.forced ? "true" : "false") + "," + sp + "\"edges\":" + sp + std::to_string(seams.edges) + "," + sp +
         "\"instances\":" + sp + std::to_string(seams.instances) + "," + sp + "\"reason\":" + sp + jsonString(seams.reason) +
         "}," + nl;
  o += pad(1) + "\"instances\":" + sp + "[" + nl;
  for (size_t i = 0; i < instances.size(); ++i) {
    const InstancePlan& ip = instances[i];
    o += pad(2) + "{\"name\":" + sp + jsonString(ip.name) + "," + sp + "\"lightmapped\":" + sp +
         (ip.lightmapped ? "true" : "false") + "," + sp + "\"reason\":" + sp + jsonString(ip.reason) + "}" +
         (i + 1 < instances.size() ? "," : "") + nl;
  }
  o += pad(1) + "]" + nl + "}";
  return o;
}

}  // namespace glim::cook
