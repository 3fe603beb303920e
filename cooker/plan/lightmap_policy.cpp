#include "cooker/plan/lightmap_policy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "cooker/pack/target_profile.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/option_table.h"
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

Result<LightmapPreparation> prepareLightmaps(Scene& scene, const BakeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string name = sceneName(scene);
  if (Status st = validateBakeOptions(options); !st) return makeError(name + ": " + st.message());
  const BakeSettings s = resolveSettings(options, &scene);
  const double T = s.texelsPerMeter;
  const std::string density = exact(T) + " texels/m";
  LightmapPreparation out;

  // 1. Size and overrides, per instance.
  enum class Choice : uint8_t { Probes, Lightmap };
  std::vector<Choice> choice(scene.instances.size(), Choice::Probes);
  std::vector<std::string> why(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    Instance& inst = scene.instances[i];
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    if (inst.dynamic) {
      why[i] = "dynamic (extras.glim.dynamic): lit by the probes at run time, invisible to the bake";
      continue;
    }
    const std::optional<bool> forced = inst.lightmap ? inst.lightmap : mesh.lightmap;
    const char* where = inst.lightmap ? "the node's" : "the mesh's";
    if (forced && !*forced) {
      why[i] = std::string(where) + " extras.glim.lightmap is false: lit by the probes";
      continue;
    }
    const InstanceExtent e = measureInstance(scene, inst);
    const double texels = e.area * T * T, width = e.extents[1] * T;
    const std::string size = figure(e.area) + " m² (" + figure(texels) + " texels at " + density + "), " +
                             figure(e.extents[1]) + " m across";
    if (forced) {
      why[i] = std::string(where) + " extras.glim.lightmap is true; " + size;
      choice[i] = Choice::Lightmap;
    } else if (texels < s.lightmapMinTexels) {
      why[i] = "small: " + size + ", under --lightmap-min-texels " + exact(s.lightmapMinTexels) +
               ": lit by the probes";
    } else if (width < s.lightmapMinWidth) {
      why[i] = "thin: " + size + " (" + num(width) + " texels), under --lightmap-min-width " +
               exact(s.lightmapMinWidth) + ": lit by the probes";
    } else {
      why[i] = "static, " + size;
      choice[i] = Choice::Lightmap;
    }
  }

  // 2. UVs, per mesh that has a lightmapped instance.
  size_t maxPage = 1u << 30;
  std::vector<format::Target> targets = options.targets;
  if (targets.empty()) targets.push_back(options.pack.target);
  for (format::Target t : targets) maxPage = std::min<size_t>(maxPage, pack::targetProfile(t).maxLightmapPage);
  std::vector<std::string> uvWhy(scene.meshes.size());  // how the mesh got its lightmap UVs, or why it has none
  std::vector<bool> hasUv(scene.meshes.size(), false);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    Mesh& mesh = scene.meshes[m];
    double minScale = -1.0;
    for (size_t i = 0; i < scene.instances.size(); ++i)
      if (choice[i] == Choice::Lightmap && scene.instances[i].mesh == int(m)) {
        const double sc = linearScale(scene, scene.instances[i]);
        minScale = minScale < 0.0 ? sc : std::min(minScale, sc);
      }
    if (minScale < 0.0) continue;
    const std::string label = meshLabel(scene, m);
    const bool authored = mesh.hasLightmapUV();
    std::string reason;  // why generate; "" = keep what is there
    if (authored && !mesh.lightmapGrid) {
      const Uv1Check c = checkUv1(mesh);
      if (c.outsideUnitSquare)
        out.warnings.push_back(label + ": TEXCOORD_1 has " + std::to_string(c.outsideUnitSquare) +
                               " vertices outside [0, 1]");
      if (c.overlapping()) {
        const std::string share = percent(c.overlapShare()) + " of its lightmap is covered twice";
        const bool replace = s.unwrap != UnwrapMode::Never && !(mesh.unwrap && !*mesh.unwrap);
        out.warnings.push_back(label + ": TEXCOORD_1 overlaps itself (" + share + ")" +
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
    uo.texelsPerUnit = T * minScale;
    uo.maxLayoutSize = int(maxPage) - 2;
    uo.threads = s.threads;
    Mesh copy = mesh;
    auto st = unwrapMesh(copy, uo, label);
    if (!st) {
      out.warnings.push_back(st.message() + "; lit by the probes");
      uvWhy[m] = "lightmap UVs could not be generated (" + st.message() + ")";
      continue;
    }
    mesh = std::move(copy);
    for (const std::string& w : st->warnings) out.warnings.push_back(w);
    hasUv[m] = true;
    uvWhy[m] = "generated lightmap UVs (" + reason + "; " + std::to_string(st->charts) + " charts, " +
               std::to_string(st->width) + "×" + std::to_string(st->height) + " texels, L2 stretch " +
               num(st->l2Stretch) + ")";
    out.unwrapped.push_back({int(m), reason, std::move(*st)});
  }

  // 3. The decision.
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    Instance& inst = scene.instances[i];
    inst.lightmapped = false;
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    if (choice[i] == Choice::Lightmap) {
      const size_t m = size_t(inst.mesh);
      inst.lightmapped = hasUv[m];
      inst.lightmapReason = why[i] + ", " + uvWhy[m] + (hasUv[m] ? ": lightmapped" : ": lit by the probes");
    } else {
      inst.lightmapReason = why[i];
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace glim::cook
