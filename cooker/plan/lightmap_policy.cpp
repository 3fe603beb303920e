#include "cooker/plan/lightmap_policy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "cooker/atlas/atlas.h"
#include "cooker/atlas/count_texels.h"
#include "cooker/pack/target_profile.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/option_table.h"
#include "cooker/unwrap/mesh_charts.h"
#include "cooker/unwrap/validate_uv1.h"

namespace glim::cook {

namespace {

std::string num(double v) {  // three significant digits
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string figure(double v) {  // whole units from 100 on, else three significant digits
  if (v < 100.0) return num(v);
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string percent(double share) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * share);
  return b;
}

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

std::string meshLabel(const Scene& scene, size_t m) {
  const std::string& n = scene.meshes[m].name;
  return sceneName(scene) + ": mesh " + std::to_string(m) + (n.empty() ? "" : " '" + n + "'");
}

// A searched density, to 4 significant digits: what the reasons and the plan print.
double roundDensity(double t) {
  const double step = std::pow(10.0, std::floor(std::log10(t)) - 3.0);
  return double(float(std::round(t / step) * step));
}

// sqrt(world area / object area): the instance's linear scale, as the atlas measures it.
double linearScale(const Scene& scene, const Instance& inst) {
  const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
  const glm::dmat4 m(inst.transform);
  double world = 0.0, object = 0.0;
  for (const Primitive& p : mesh.primitives)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      const glm::dvec3 a(p.positions[p.indices[t]]), b(p.positions[p.indices[t + 1]]), c(p.positions[p.indices[t + 2]]);
      object += 0.5 * glm::length(glm::cross(b - a, c - a));
      const glm::dvec3 wa(m * glm::dvec4(a, 1.0)), wb(m * glm::dvec4(b, 1.0)), wc(m * glm::dvec4(c, 1.0));
      world += 0.5 * glm::length(glm::cross(wb - wa, wc - wa));
    }
  return object > 0.0 ? std::sqrt(world / object) : 1.0;
}

}  // namespace

InstanceExtent measureInstance(const Scene& scene, const Instance& inst) {
  InstanceExtent e;
  if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) return e;
  const glm::dmat4 m(inst.transform);
  // Principal axes of the surface: area-weighted covariance of the triangles (each
  // triangle's own second moment included, so a single quad has its true spread).
  glm::dvec3 mean(0.0);
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      glm::dvec3 v[3];
      for (int k = 0; k < 3; ++k) v[k] = glm::dvec3(m * glm::dvec4(glm::dvec3(p.positions[p.indices[t + size_t(k)]]), 1.0));
      const double a = 0.5 * glm::length(glm::cross(v[1] - v[0], v[2] - v[0]));
      if (!(a > 0.0)) continue;
      e.area += a;
      mean += a * (v[0] + v[1] + v[2]) / 3.0;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d q(v[k].x, v[k].y, v[k].z);
        second += (a / 3.0) * q * q.transpose();
      }
    }
  if (!(e.area > 0.0)) return e;
  mean /= e.area;
  const Eigen::Vector3d mu(mean.x, mean.y, mean.z);
  const Eigen::Matrix3d cov = second / e.area - mu * mu.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const Eigen::Matrix3d axes = solver.eigenvectors();  // ascending eigenvalues
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
    for (uint32_t i : p.indices) {
      const glm::dvec3 w(m * glm::dvec4(glm::dvec3(p.positions[i]), 1.0));
      const Eigen::Vector3d q(w.x, w.y, w.z);
      for (int k = 0; k < 3; ++k) {
        const double d = axes.col(k).dot(q);
        lo[k] = std::min(lo[k], d);
        hi[k] = std::max(hi[k], d);
      }
    }
  double ext[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  std::sort(ext, ext + 3, [](double a, double b) { return a > b; });
  for (int k = 0; k < 3; ++k) e.extents[k] = ext[k];
  return e;
}

namespace {

// What one density gives: every instance's choice, every unwrapped mesh's layout, the atlas.
struct Trial {
  double texelsPerMeter = 0.0;
  std::vector<uint8_t> lightmapped;          // per instance, before the UVs (the policy's choice)
  std::vector<std::optional<Mesh>> meshes;   // per mesh: with generated UVs at this density
  std::vector<std::string> layoutWarnings;
  std::vector<std::string> layoutErrors;     // per mesh: why its layout failed at this density
  AtlasLayout atlas;
  size_t texels = 0;
  int sharedMeshes = 0;                      // meshes whose charts share one layout
};

}  // namespace

std::string describeDensity(const LightmapDensity& d) {
  char b[256];
  std::string from = d.source;
  if (d.budget > 0.0)
    from += (d.source == "--lightmap-budget" ? " " : ", ") + std::to_string(std::llround(d.budget)) +
            (d.source == "--lightmap-budget" ? "" : " texels") + "; " + std::to_string(d.steps) +
            (d.steps == 1 ? " density tried" : " densities tried");
  std::snprintf(b, sizeof b, "%.4g texels/m (%s): ", double(d.texelsPerMeter), from.c_str());
  std::string out = std::string("density ") + b;
  if (d.pages == 0) return out + "nothing lightmapped";
  std::snprintf(b, sizeof b, "%zu texels on %d page%s of %d², occupancy %.1f %%", d.texels, d.pages,
                d.pages == 1 ? "" : "s", d.pageSize, 100.0 * d.occupancy);
  return out + b;
}

Result<LightmapPreparation> prepareLightmaps(Scene& scene, const BakeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string name = sceneName(scene);
  if (Status st = validateBakeOptions(options); !st) return makeError(name + ": " + st.message());
  const BakeSettings s = resolveSettings(options, nullptr);
  LightmapPreparation out;

  // Where the density comes from (docs/bake.md "Density and probes").
  std::vector<format::Target> targets = options.targets;
  if (targets.empty()) targets.push_back(options.pack.target);
  size_t maxPage = 1u << 30;
  double targetBudget = 0.0;
  std::string budgetTarget;
  for (format::Target t : targets) {
    maxPage = std::min<size_t>(maxPage, pack::targetProfile(t).maxLightmapPage);
    const double b = pack::defaultLightmapBudget(t);
    if (targetBudget == 0.0 || b < targetBudget) {
      targetBudget = b;
      budgetTarget = pack::targetProfile(t).name;
    }
  }
  LightmapDensity density;
  if (options.texelsPerMeter > 0.0f) {
    density.texelsPerMeter = options.texelsPerMeter;
    density.source = "--texels-per-meter";
  } else if (options.lightmapBudget > 0.0) {
    density.budget = options.lightmapBudget;
    density.source = "--lightmap-budget";
  } else if (scene.texelsPerMeter) {
    density.texelsPerMeter = *scene.texelsPerMeter;
    density.source = "extras.glim.texelsPerMeter";
  } else {
    density.budget = targetBudget;
    density.source = "the " + budgetTarget + " target's default lightmap budget";
  }

  // 1. What does not depend on the density: dynamic, forced, the surface's size.
  enum class Choice : uint8_t { Probes, Lightmap, Policy };
  std::vector<Choice> base(scene.instances.size(), Choice::Probes);
  std::vector<std::string> fixedWhy(scene.instances.size());
  std::vector<InstanceExtent> extent(scene.instances.size());
  std::vector<double> scale(scene.instances.size(), 1.0);
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    if (inst.dynamic) {
      fixedWhy[i] = "dynamic (extras.glim.dynamic): lit by the probes at run time, invisible to the bake";
      continue;
    }
    const std::optional<bool> forced = inst.lightmap ? inst.lightmap : mesh.lightmap;
    if (forced && !*forced) {
      fixedWhy[i] = std::string(inst.lightmap ? "the node's" : "the mesh's") + " extras.glim.lightmap is false: lit by the probes";
      continue;
    }
    extent[i] = measureInstance(scene, inst);
    scale[i] = linearScale(scene, inst);
    base[i] = forced ? Choice::Lightmap : Choice::Policy;
  }
  auto densityOf = [&](size_t i, double T) {
    return scene.instances[i].texelsPerMeter ? double(*scene.instances[i].texelsPerMeter) : T;
  };
  auto choose = [&](size_t i, double T) {
    if (base[i] != Choice::Policy) return base[i] == Choice::Lightmap;
    const double t = densityOf(i, T);
    return !(extent[i].area * t * t < s.lightmapMinTexels) && !(extent[i].extents[1] * t < s.lightmapMinWidth);
  };

  // 2. Per mesh that may be lightmapped: how it gets its lightmap UVs, and its charts when
  //    they are generated (the charts do not depend on the density, their layout does).
  std::vector<std::string> uvWhy(scene.meshes.size());   // how the mesh got its lightmap UVs, or why it has none
  std::vector<std::string> reasonOf(scene.meshes.size()); // why generate; "" = keep what is there
  std::vector<std::vector<std::string>> uvWarnings(scene.meshes.size());
  std::vector<bool> hasUv(scene.meshes.size(), false), candidate(scene.meshes.size(), false);
  std::vector<std::optional<MeshCharts>> charts(scene.meshes.size());
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (base[i] != Choice::Probes) candidate[size_t(scene.instances[i].mesh)] = true;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    if (!candidate[m]) continue;
    const Mesh& mesh = scene.meshes[m];
    const std::string label = meshLabel(scene, m);
    const bool authored = mesh.hasLightmapUV();
    std::string reason;
    if (authored && !mesh.lightmapGrid) {
      const Uv1Check c = checkUv1(mesh);
      if (c.outsideUnitSquare)
        uvWarnings[m].push_back(label + ": TEXCOORD_1 has " + std::to_string(c.outsideUnitSquare) +
                                " vertices outside [0, 1]");
      if (c.overlapping()) {
        const std::string share = percent(c.overlapShare()) + " of its lightmap is covered twice";
        const bool replace = s.unwrap != UnwrapMode::Never && !(mesh.unwrap && !*mesh.unwrap);
        uvWarnings[m].push_back(label + ": TEXCOORD_1 overlaps itself (" + share + ")" +
                                (replace ? "; replaced by generated lightmap UVs"
                                         : s.unwrap == UnwrapMode::Never ? "; kept (--unwrap never)"
                                                                         : "; kept (extras.glim.unwrap is false)"));
        if (replace && s.unwrap == UnwrapMode::Auto) reason = "authored TEXCOORD_1 overlaps itself (" + share + ")";
      }
    }
    if (s.unwrap == UnwrapMode::Always) reason = "--unwrap always";
    else if (s.unwrap == UnwrapMode::Auto && mesh.unwrap && *mesh.unwrap) reason = "extras.glim.unwrap is true";
    else if (s.unwrap == UnwrapMode::Auto && !authored && !(mesh.unwrap && !*mesh.unwrap)) reason = "no TEXCOORD_1";
    if (s.unwrap == UnwrapMode::Never || (mesh.unwrap && !*mesh.unwrap && s.unwrap == UnwrapMode::Auto)) reason.clear();
    if (reason.empty()) {
      hasUv[m] = authored;
      uvWhy[m] = authored ? (mesh.lightmapGrid ? "generated lightmap UVs" : "authored lightmap UVs (TEXCOORD_1)")
                          : s.unwrap == UnwrapMode::Never ? "no lightmap UVs (TEXCOORD_1) and --unwrap never"
                                                          : "no lightmap UVs (TEXCOORD_1) and extras.glim.unwrap is false";
      continue;
    }
    UnwrapOptions uo;
    uo.threads = s.threads;
    auto c = chartMesh(mesh, uo, label);
    if (!c) {
      uvWarnings[m].push_back(c.message() + "; lit by the probes");
      uvWhy[m] = "lightmap UVs could not be generated (" + c.message() + ")";
      continue;
    }
    reasonOf[m] = reason;
    hasUv[m] = true;
    charts[m] = std::move(*c);
  }

  // 3. One density: the policy's choices at it, the generated meshes' layouts, the atlas and
  //    its texels. Meshes with one lightmapped instance share one layout of all their charts
  //    (one atlas rectangle, no space lost around each mesh's layout) while it fits a page;
  //    meshes with several instances keep a layout of their own that the atlas scales per
  //    instance.
  const int maxLayout = int(maxPage) - 2;  // the atlas's padding around a rectangle
  Scene trialScene;
  trialScene.sourcePath = scene.sourcePath;
  trialScene.instances = scene.instances;
  trialScene.meshes.resize(scene.meshes.size());  // those with generated UVs: set per density below
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (!charts[m]) trialScene.meshes[m] = scene.meshes[m];
  auto evaluate = [&](double T, bool keepMeshes, int attempts) -> Result<Trial> {
    Trial t;
    t.texelsPerMeter = T;
    t.lightmapped.assign(scene.instances.size(), 0);
    t.meshes.resize(scene.meshes.size());
    t.layoutErrors.resize(scene.meshes.size());
    std::vector<double> layoutDensity(scene.meshes.size(), -1.0);
    std::vector<int> users(scene.meshes.size(), 0);
    for (size_t i = 0; i < scene.instances.size(); ++i) {
      if (base[i] == Choice::Probes || !choose(i, T)) continue;
      t.lightmapped[i] = 1;
      const size_t m = size_t(scene.instances[i].mesh);
      const double d = densityOf(i, T) * scale[i];
      layoutDensity[m] = layoutDensity[m] < 0.0 ? d : std::min(layoutDensity[m], d);
      ++users[m];
    }
    std::vector<size_t> shared, own;
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      if (charts[m] && users[m] > 0) (users[m] == 1 ? shared : own).push_back(m);
    std::vector<std::string> warnings;
    if (shared.size() > 1) {
      std::vector<unwrap::ChartShape> all;
      std::vector<size_t> first;
      for (size_t m : shared) {
        first.push_back(all.size());
        for (const unwrap::ChartShape& c : charts[m]->shapes) {
          unwrap::ChartShape scaled = c;
          for (glm::dvec2& u : scaled.uv) u *= layoutDensity[m];
          all.push_back(std::move(scaled));
        }
      }
      const unwrap::ChartLayout joint = unwrap::packCharts(all, 1.0, UnwrapOptions{}.padding, true, attempts);
      if (std::max(joint.width, joint.height) <= maxLayout) {
        for (size_t k = 0; k < shared.size(); ++k) {
          const size_t m = shared[k];
          const std::vector<unwrap::ChartPlacement> mine(joint.charts.begin() + long(first[k]),
                                                         joint.charts.begin() + long(first[k] + charts[m]->shapes.size()));
          Mesh mesh = scene.meshes[m];
          UnwrapStats st = applyCharts(mesh, *charts[m], mine, layoutDensity[m], joint.width, joint.height, 0);
          if (keepMeshes) out.unwrapped.push_back({int(m), reasonOf[m], std::move(st)});
          t.meshes[m] = std::move(mesh);
        }
        t.sharedMeshes = int(shared.size());
        shared.clear();
      }
    }
    for (size_t list = 0; list < 2; ++list)
      for (size_t m : list == 0 ? shared : own) {
        UnwrapOptions uo;
        uo.texelsPerUnit = layoutDensity[m];
        uo.maxLayoutSize = maxLayout;
        uo.packAttempts = attempts;
        auto layout = layoutCharts(*charts[m], uo, meshLabel(scene, m), warnings);
        if (!layout) {  // its instances go to the probes at this density
          t.layoutErrors[m] = layout.message();
          continue;
        }
        Mesh mesh = scene.meshes[m];
        UnwrapStats st = applyCharts(mesh, *charts[m], layout->charts, layout->texelsPerUnit, layout->width, layout->height);
        if (keepMeshes) out.unwrapped.push_back({int(m), reasonOf[m], std::move(st)});
        t.meshes[m] = std::move(mesh);
      }
    t.layoutWarnings = warnings;
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      if (charts[m]) trialScene.meshes[m] = t.meshes[m] ? *t.meshes[m] : scene.meshes[m];
    for (size_t i = 0; i < scene.instances.size(); ++i) {
      const size_t m = size_t(scene.instances[i].mesh);
      trialScene.instances[i].lightmapped = t.lightmapped[i] && hasUv[m] && t.layoutErrors[m].empty();
    }
    bool any = false;
    for (const Instance& inst : trialScene.instances) any |= inst.lightmapped;
    if (any) {
      AtlasOptions ao;
      ao.texelsPerMeter = float(T);
      ao.maxPageSize = int(maxPage);
      auto atlas = packAtlas(trialScene, ao);
      if (!atlas) return makeError(name + ": " + atlas.message());
      t.atlas = std::move(*atlas);
      t.texels = countAtlasTexels(trialScene, t.atlas);
    }
    if (!keepMeshes) t.meshes.clear();
    return t;
  };

  // 4. The density: given, or searched. The texel count grows about as T² but not exactly
  //    (chart padding, rounding to whole texels, the 4-texel minimum rectangles, instances
  //    that the policy turns to probes below some density), so the search is a secant on
  //    log(texels) against log(T), bracketed, on the packed atlas's actual texel count: the
  //    largest density tried whose count is within the budget wins.
  double T = density.texelsPerMeter;
  if (density.budget > 0.0) {
    double area = 0.0;
    for (size_t i = 0; i < scene.instances.size(); ++i)
      if (base[i] != Choice::Probes && !scene.instances[i].texelsPerMeter) area += extent[i].area;
    const double B = density.budget;
    T = area > 0.0 ? roundDensity(std::clamp(std::sqrt(B / area), 1e-3, 1e4)) : 4.0;
    double lo = 0.0, hi = 0.0, bestT = 0.0;     // lo: largest T within budget; hi: smallest above
    size_t bestTexels = 0;
    double prevT = 0.0, prevTexels = 0.0;
    for (int step = 0; step < 16; ++step) {
      auto trial = evaluate(T, false, 1);
      if (!trial) return trial.error();
      ++density.steps;
      const double c = double(trial->texels);
      if (c <= B) {
        if (T > lo) lo = T;
        if (T >= bestT) {
          bestT = T;
          bestTexels = trial->texels;
        }
      } else if (hi == 0.0 || T < hi) {
        hi = T;
      }
      if (area <= 0.0 || (c <= B && c >= 0.97 * B)) break;
      if (hi > 0.0 && lo > 0.0 && hi / lo < 1.002) break;
      double k = 2.0;  // texels ∝ T^k
      if (prevT > 0.0 && prevTexels > 0.0 && c > 0.0 && prevT != T && prevTexels != c)
        k = std::clamp(std::log(c / prevTexels) / std::log(T / prevT), 0.5, 4.0);
      prevT = T;
      prevTexels = c;
      double next = c > 0.0 ? T * std::pow(0.985 * B / c, 1.0 / k) : T * 4.0;
      if (lo > 0.0 && next <= lo) next = hi > 0.0 ? std::sqrt(lo * hi) : lo * 1.05;
      if (hi > 0.0 && next >= hi) next = lo > 0.0 ? std::sqrt(lo * hi) : hi * 0.9;
      T = roundDensity(std::clamp(next, 1e-3, 1e4));
    }
    if (bestT > 0.0) {
      T = bestT;
    } else {
      T = hi > 0.0 ? hi : T;
      out.warnings.push_back(name + ": the lightmap budget of " + std::to_string(std::llround(B)) +
                             " texels is too small for what must be lightmapped; baking at " + num(T) +
                             " texels/m");
    }
    (void)bestTexels;
  }

  // 5. The chosen density, laid out with every strip width the packers try (the search used
  //    one: the texel count hardly depends on it); should that count exceed the budget, the
  //    density steps down until it does not.
  Result<Trial> finalTrial = evaluate(T, true, 3);
  if (!finalTrial) return finalTrial.error();
  for (int fix = 0; fix < 4 && density.budget > 0.0 && double(finalTrial->texels) > density.budget; ++fix) {
    T = roundDensity(T * std::min(0.999, std::sqrt(density.budget / double(finalTrial->texels))));
    out.unwrapped.clear();
    finalTrial = evaluate(T, true, 3);
    if (!finalTrial) return finalTrial.error();
    ++density.steps;
  }
  Trial& chosen = *finalTrial;
  density.texelsPerMeter = float(T);
  density.texels = chosen.texels;
  density.pages = chosen.atlas.pageCount;
  density.pageSize = chosen.atlas.pageSize;
  density.occupancy = chosen.atlas.pageCount > 0 ? double(chosen.texels) / (double(chosen.atlas.pageCount) *
                                                                             double(chosen.atlas.pageSize) *
                                                                             double(chosen.atlas.pageSize))
                                                 : 0.0;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    bool used = false;
    for (size_t i = 0; i < scene.instances.size(); ++i) used |= chosen.lightmapped[i] && size_t(scene.instances[i].mesh) == m;
    if (!used) continue;
    for (const std::string& w : uvWarnings[m]) out.warnings.push_back(w);
    if (!chosen.layoutErrors[m].empty()) {
      out.warnings.push_back(chosen.layoutErrors[m] + "; lit by the probes");
      hasUv[m] = false;
      uvWhy[m] = "lightmap UVs could not be generated (" + chosen.layoutErrors[m] + ")";
    }
    if (chosen.meshes[m]) {
      scene.meshes[m] = std::move(*chosen.meshes[m]);
      for (const UnwrappedMesh& u : out.unwrapped)
        if (size_t(u.mesh) == m) {
          const UnwrapStats& st = u.stats;
          uvWhy[m] = "generated lightmap UVs (" + reasonOf[m] + "; " + std::to_string(st.charts) + " charts, " +
                     std::to_string(st.width) + "×" + std::to_string(st.height) + " texels" +
                     (scene.meshes[m].lightmapGrid && scene.meshes[m].lightmapGrid->group >= 0
                          ? " shared with " + std::to_string(chosen.sharedMeshes - 1) + " other meshes"
                          : std::string()) +
                     ", L2 stretch " + num(st.l2Stretch) + ")";
          for (const std::string& w : st.warnings) out.warnings.push_back(w);
        }
    }
  }
  // Only the unwrapped meshes that are used.
  std::vector<UnwrappedMesh> used;
  for (UnwrappedMesh& u : out.unwrapped)
    if (chosen.meshes[size_t(u.mesh)]) used.push_back(std::move(u));
  out.unwrapped = std::move(used);
  for (const std::string& w : chosen.layoutWarnings) out.warnings.push_back(w);

  // 6. The decision and its reason, per instance.
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    Instance& inst = scene.instances[i];
    inst.lightmapped = false;
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    if (base[i] == Choice::Probes) {
      inst.lightmapReason = fixedWhy[i];
      continue;
    }
    const double t = densityOf(i, T);
    const InstanceExtent& e = extent[i];
    const double texels = e.area * t * t, width = e.extents[1] * t;
    const std::string at = exact(t) + " texels/m" + (inst.texelsPerMeter ? " (the node's extras.glim.texelsPerMeter)" : "");
    const std::string size = figure(e.area) + " m² (" + figure(texels) + " texels at " + at + "), " +
                             figure(e.extents[1]) + " m across";
    std::string why;
    if (base[i] == Choice::Lightmap) {
      why = std::string(inst.lightmap ? "the node's" : "the mesh's") + " extras.glim.lightmap is true; " + size;
    } else if (!chosen.lightmapped[i]) {
      inst.lightmapReason = texels < s.lightmapMinTexels
                                ? "small: " + size + ", under --lightmap-min-texels " + exact(s.lightmapMinTexels) +
                                      ": lit by the probes"
                                : "thin: " + size + " (" + num(width) + " texels), under --lightmap-min-width " +
                                      exact(s.lightmapMinWidth) + ": lit by the probes";
      continue;
    } else {
      why = "static, " + size;
    }
    const size_t m = size_t(inst.mesh);
    inst.lightmapped = hasUv[m];
    inst.lightmapReason = why + ", " + uvWhy[m] + (hasUv[m] ? ": lightmapped" : ": lit by the probes");
  }
  scene.lightmapDensity = density;
  out.density = density;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace glim::cook
