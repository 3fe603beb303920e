#include "cooker/radiosity/metal_environment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cooker/envmap/prefilter_sky.h"
#include "runtime/format/environment_view.h"
#include "runtime/math/octahedral.h"

namespace glim::cook {

namespace {

// Bilinear lookup of a raw octahedral capture (n×n rays through the texel centres of
// math::environmentTexelDirection), clamped half a texel inside like environmentUv.
glm::vec3 rawLookup(const glm::vec3* raw, int n, const glm::vec3& d) {
  const glm::vec2 p = math::octEncode(d);
  const float x = std::clamp((p.x * 0.5f + 0.5f) * float(n) - 0.5f, 0.0f, float(n - 1));
  const float y = std::clamp((p.y * 0.5f + 0.5f) * float(n) - 0.5f, 0.0f, float(n - 1));
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
  const float tx = x - float(x0), ty = y - float(y0);
  auto at = [&](int i, int j) { return raw[size_t(j) * size_t(n) + size_t(i)]; };
  return glm::mix(glm::mix(at(x0, y0), at(x1, y0), tx), glm::mix(at(x0, y1), at(x1, y1), tx), ty);
}

}  // namespace

bool isMetallicMaterial(const Material& m) { return m.metallicFactor > 0.5f; }

MetalEnvironments::MetalEnvironments(const Scene& scene, const MetalEnvironmentOptions& options)
    : scene_(scene), options_(options) {
  gridOf_.assign(scene.instances.size(), -1);
  metallic_.resize(scene.instances.size());
  Bounds box;
  for (size_t ii = 0; ii < scene.instances.size(); ++ii) {
    const Instance& inst = scene.instances[ii];
    if (inst.dynamic || inst.mesh < 0) continue;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    metallic_[ii].assign(mesh.primitives.size(), 0);
    Bounds metal;
    float roughLo = 1.0f, roughHi = 0.0f;  // the metallic materials' roughness range
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const Primitive& prim = mesh.primitives[pi];
      const bool m = prim.material >= 0 && size_t(prim.material) < scene.materials.size() &&
                     isMetallicMaterial(scene.materials[size_t(prim.material)]);
      metallic_[ii][pi] = m ? 1 : 0;
      if (m) {
        const Material& mat = scene.materials[size_t(prim.material)];
        const float hi = std::clamp(mat.roughnessFactor, 0.0f, 1.0f);
        roughLo = std::min(roughLo, mat.metallicRoughnessTexture.valid() ? 0.0f : hi);  // a texture scales it down
        roughHi = std::max(roughHi, hi);
      }
      for (const glm::vec3& v : prim.positions) {
        const glm::vec3 w(inst.transform * glm::vec4(v, 1.0f));
        box.extend(w);
        if (m) metal.extend(w);
      }
    }
    if (!metal.empty) {
      Grid g;
      g.instance = int(ii);
      g.lo = metal.min;
      g.hi = metal.max;
      g.first = probes_.size();
      // The levels that bracket [roughLo, roughHi] (math::environmentLevel reads floor and floor + 1).
      const std::vector<float>& ladder = options_.roughness;
      g.levelNeeded.assign(ladder.size(), 0);
      for (size_t l = 0; l < ladder.size(); ++l) {
        const bool below = l + 1 < ladder.size() && ladder[l + 1] <= roughLo;
        const bool above = l > 0 && ladder[l - 1] >= roughHi;
        g.levelNeeded[l] = below || above ? 0 : 1;
      }
      for (int k = 0; k < 3; ++k) {
        const float cells = options_.probeSpacing > 0.0f ? std::round((g.hi[k] - g.lo[k]) / options_.probeSpacing) : 1.0f;
        g.count[k] = std::clamp(int(cells), 1, std::max(1, options_.maxProbesPerAxis));
      }
      for (int z = 0; z < g.count.z; ++z)
        for (int y = 0; y < g.count.y; ++y)
          for (int x = 0; x < g.count.x; ++x) {
            Probe p;
            p.instance = int(ii);
            const glm::vec3 t = (glm::vec3(x, y, z) + 0.5f) / glm::vec3(g.count);
            p.centre = g.lo + t * (g.hi - g.lo);
            probes_.push_back(std::move(p));
          }
      gridOf_[ii] = int(grids_.size());
      grids_.push_back(g);
    }
  }
  if (!box.empty) {
    boxLo_ = box.min;
    boxHi_ = box.max;
  }
}

int MetalEnvironments::gridOf(int instance) const {
  return instance >= 0 && size_t(instance) < gridOf_.size() ? gridOf_[size_t(instance)] : -1;
}

bool MetalEnvironments::metallic(int instance, int primitive) const {
  if (instance < 0 || size_t(instance) >= metallic_.size()) return false;
  const auto& m = metallic_[size_t(instance)];
  return primitive >= 0 && size_t(primitive) < m.size() && m[size_t(primitive)] != 0;
}

std::vector<glm::vec3> MetalEnvironments::probeCentres() const {
  std::vector<glm::vec3> out;
  for (const Probe& p : probes_) out.push_back(p.centre);
  return out;
}

uint64_t MetalEnvironments::capture(const RadianceCapture& backend, const RadianceFn& radiance,
                                    const std::vector<std::vector<envmap::DeltaLight>>& nearLights,
                                    const std::vector<std::vector<envmap::DeltaLight>>& farLights) {
  if (probes_.empty() || !supported_) return 0;
  const int n = std::max(2, options_.captureSize);
  const size_t perProbe = size_t(n) * size_t(n);
  std::vector<TraceRay> rays;
  rays.reserve(probes_.size() * perProbe);
  for (const Probe& p : probes_)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        rays.push_back({p.centre, math::environmentTexelDirection(uint32_t(i), uint32_t(j), uint32_t(n)), p.instance});
  // Every ray is traced before any probe's environment changes: the radiance function may read them.
  const std::vector<glm::vec3> raw = backend.radianceAlong(rays, radiance, options_.threads);
  if (raw.size() != rays.size()) {
    supported_ = false;
    return 0;
  }
  envmap::EnvironmentOptions eo;
  eo.size = options_.size;
  eo.roughness = options_.roughness;
  eo.ggxSamples = options_.ggxSamples;
  eo.supersamples = 2;
  eo.threads = options_.threads;
  // Filtered importance sampling (Křivánek & Colbert 2008): the wide lobes' few samples read a
  // box-filtered copy of the capture (blurDivisor² raw texels each, about their spacing), so
  // that a small bright source is not hit or missed by chance. Levels from `wideFrom` on.
  const uint32_t levels = uint32_t(eo.roughness.size());
  uint32_t wideFrom = levels;
  for (uint32_t l = 1; l < levels; ++l)
    if (eo.roughness[l] >= options_.wideRoughness) {
      wideFrom = l;
      break;
    }
  envmap::EnvironmentOptions narrow = eo, wide = eo;
  narrow.roughness.assign(eo.roughness.begin(), eo.roughness.begin() + wideFrom);
  wide.roughness.assign(1, 0.0f);
  wide.roughness.insert(wide.roughness.end(), eo.roughness.begin() + wideFrom, eo.roughness.end());
  wide.supersamples = 1;
  const int nb = std::max(1, n / std::max(1, options_.blurDivisor));
  const size_t levelTexels = size_t(eo.size) * eo.size;
  for (size_t k = 0; k < probes_.size(); ++k) {
    const glm::vec3* r = &raw[k * perProbe];
    const std::vector<uint8_t>& needed = grids_[size_t(gridOf(probes_[k].instance))].levelNeeded;
    narrow.levelNeeded.assign(needed.begin(), needed.begin() + wideFrom);
    wide.levelNeeded.assign(1, 0);
    wide.levelNeeded.insert(wide.levelNeeded.end(), needed.begin() + wideFrom, needed.end());
    const bool anyWide = std::find(needed.begin() + wideFrom, needed.end(), uint8_t(1)) != needed.end();
    const std::vector<envmap::DeltaLight> none, &lightsHere = k < nearLights.size() ? nearLights[k] : none;
    auto prefiltered = envmap::prefilterRadiance([r, n](const glm::vec3& d) { return rawLookup(r, n, d); }, narrow, lightsHere);
    if (!prefiltered) {
      supported_ = false;
      return 0;
    }
    if (wideFrom < levels && !anyWide) {
      prefiltered->resize(prefiltered->size() + levelTexels * (levels - wideFrom), glm::vec3(0.0f));
    } else if (wideFrom < levels) {
      std::vector<glm::vec3> blurred(size_t(nb) * size_t(nb), glm::vec3(0.0f));
      const int f = n / nb;
      for (int j = 0; j < nb * f; ++j)
        for (int i = 0; i < nb * f; ++i) blurred[size_t(j / f) * size_t(nb) + size_t(i / f)] += r[size_t(j) * size_t(n) + size_t(i)];
      for (glm::vec3& v : blurred) v /= float(f * f);
      auto wideLevels = envmap::prefilterRadiance(
          [&blurred, nb](const glm::vec3& d) { return rawLookup(blurred.data(), nb, d); }, wide, lightsHere);
      if (!wideLevels) {
        supported_ = false;
        return 0;
      }
      prefiltered->insert(prefiltered->end(), wideLevels->begin() + std::ptrdiff_t(levelTexels), wideLevels->end());
    }
    Probe& p = probes_[k];
    p.current = envmap::encodeEnvironment(*prefiltered, eo);
    if (p.sum.empty()) p.sum.assign(prefiltered->size(), glm::vec3(0.0f));
    for (size_t t = 0; t < p.sum.size(); ++t) p.sum[t] += (*prefiltered)[t];
    p.total = envmap::encodeEnvironment(p.sum, eo);
    const bool far = k < farLights.size() && !farLights[k].empty();
    if (far || !p.currentFar.rgba.empty()) {
      envmap::EnvironmentOptions farOptions = eo;
      farOptions.levelNeeded = needed;
      auto distant = envmap::prefilterRadiance({}, farOptions, far ? farLights[k] : std::vector<envmap::DeltaLight>{});
      if (!distant) {
        supported_ = false;
        return 0;
      }
      p.currentFar = far ? envmap::encodeEnvironment(*distant, eo) : format::Environment{};
      if (p.sumFar.empty()) p.sumFar.assign(distant->size(), glm::vec3(0.0f));
      for (size_t t = 0; t < p.sumFar.size(); ++t) p.sumFar[t] += (*distant)[t];
      p.totalFar = envmap::encodeEnvironment(p.sumFar, eo);
    }
  }
  hasCurrent_ = true;
  return uint64_t(rays.size());
}

glm::vec3 MetalEnvironments::lookupDirection(int probe, const glm::vec3& position, const glm::vec3& dir) const {
  const glm::vec3 c = probes_[size_t(probe)].centre;
  // Where the ray position + t·dir leaves the scene's bounds (the proxy of its surroundings).
  float t = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (dir[k] > 1e-8f) t = std::min(t, (boxHi_[k] - position[k]) / dir[k]);
    else if (dir[k] < -1e-8f) t = std::min(t, (boxLo_[k] - position[k]) / dir[k]);
  }
  if (!(t > 0.0f) || !std::isfinite(t)) return dir;  // on or outside the proxy: no correction
  const glm::vec3 v = position + t * dir - c;
  const float len = glm::length(v);
  return len > 1e-6f ? v / len : dir;
}

glm::vec3 MetalEnvironments::reflected(int grid, const glm::vec3& position, const glm::vec3& dir, float roughness,
                                       bool total) const {
  if (grid < 0 || size_t(grid) >= grids_.size()) return glm::vec3(0.0f);
  const Grid& g = grids_[size_t(grid)];
  // Trilinear over the captures around the position (clamped to the grid).
  glm::ivec3 i0(0);
  glm::vec3 t(0.0f);
  for (int k = 0; k < 3; ++k) {
    if (g.count[k] <= 1) continue;
    const float extent = g.hi[k] - g.lo[k];
    const float u = extent > 0.0f ? (position[k] - g.lo[k]) / extent * float(g.count[k]) - 0.5f : 0.0f;
    const float c = std::clamp(u, 0.0f, float(g.count[k] - 1));
    i0[k] = std::min(int(c), g.count[k] - 2);
    t[k] = c - float(i0[k]);
  }
  glm::vec3 sum(0.0f);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 o((corner & 1) != 0, (corner & 2) != 0, (corner & 4) != 0);
    float w = 1.0f;
    bool skip = false;
    for (int k = 0; k < 3; ++k) {
      if (g.count[k] <= 1) {
        skip |= o[k] != 0;
        continue;
      }
      w *= o[k] ? t[k] : 1.0f - t[k];
    }
    if (skip || !(w > 0.0f)) continue;
    const glm::ivec3 c = i0 + o;
    const size_t probe = g.first + size_t((c.z * g.count.y + c.y) * g.count.x + c.x);
    sum += w * probeRadiance(probe, position, dir, roughness, total);
  }
  return sum;
}

glm::vec3 MetalEnvironments::probeRadiance(size_t probe, const glm::vec3& position, const glm::vec3& dir, float roughness,
                                           bool total) const {
  const format::Environment& e = total ? probes_[probe].total : probes_[probe].current;
  if (e.rgba.empty()) return glm::vec3(0.0f);
  // The correction is exact for a mirror lobe; a wide lobe gathers from the whole proxy, where a
  // single projected direction tilts it towards whichever wall is nearer: it fades out with
  // alpha = roughness² (none at roughness 1, where the lobe is the cosine about the normal).
  const float alpha = roughness * roughness;
  const glm::vec3 d = glm::mix(lookupDirection(probe, position, dir), dir, alpha);
  const float len = glm::length(d);
  glm::vec3 out = format::sampleEnvironment(e, len > 1e-6f ? d / len : dir, roughness);
  const format::Environment& far = total ? probes_[probe].totalFar : probes_[probe].currentFar;
  if (!far.rgba.empty()) out += format::sampleEnvironment(far, dir, roughness);
  return out;
}

}  // namespace glim::cook
