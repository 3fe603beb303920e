#include "cooker/envmap/prefilter_sky.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cooker/parallel/parallel_for.h"
#include "cooker/radiosity/sky.h"
#include "runtime/math/brdf.h"
#include "runtime/math/environment.h"
#include "runtime/math/octahedral.h"

namespace glim::envmap {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string str(uint64_t v) { return std::to_string(v); }

// Orthonormal basis around a unit n (Duff et al., JCGT 2017): continuous except at n.z = 0's sign flip,
// and the same for the same n, which is all the estimator needs.
void basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}

// GGX half vectors of one level in the tangent frame (z along n), with their n·l weights.
struct LobeSample {
  glm::dvec3 h;
  double nDotL;
};

std::vector<LobeSample> lobeSamples(float roughness, uint32_t count) {
  const double alpha = double(roughness) * double(roughness);
  std::vector<LobeSample> out;
  out.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    const glm::vec2 xi = hammersley(i, count);
    const double phi = 2.0 * kPi * double(xi.x);
    const double u = double(xi.y);
    const double cosTheta = std::sqrt((1.0 - u) / (1.0 + (alpha * alpha - 1.0) * u));
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const double nDotL = 2.0 * cosTheta * cosTheta - 1.0;  // l = 2(v·h)h - v with v = n
    if (nDotL <= 0.0) continue;
    out.push_back({glm::dvec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta), nDotL});
  }
  return out;
}

template <class Source>
glm::dvec3 radiance(const Source& source, const glm::dvec3& d) {
  const glm::vec3 c = source(glm::vec3(d));
  glm::dvec3 out;
  for (int k = 0; k < 3; ++k) out[k] = std::isfinite(c[k]) && c[k] > 0.0f ? double(c[k]) : 0.0;
  return out;
}

template <class Source>
glm::vec3 mirrorTexel(const Source& sky, uint32_t i, uint32_t j, uint32_t size, uint32_t n) {
  glm::dvec3 sum(0.0);
  const float s = float(size);
  for (uint32_t sy = 0; sy < n; ++sy) {
    for (uint32_t sx = 0; sx < n; ++sx) {
      const float x = (float(i) + (float(sx) + 0.5f) / float(n)) / s * 2.0f - 1.0f;
      const float y = (float(j) + (float(sy) + 0.5f) / float(n)) / s * 2.0f - 1.0f;
      sum += radiance(sky, glm::dvec3(math::octDecode(glm::vec2(x, y))));
    }
  }
  return glm::vec3(sum / double(n * n));
}

template <class Source>
glm::vec3 lobeTexel(const Source& sky, const glm::vec3& nf, const std::vector<LobeSample>& lobe) {
  const glm::dvec3 n(nf);
  glm::dvec3 t, b;
  basis(n, t, b);
  glm::dvec3 sum(0.0);
  double weight = 0.0;
  for (const LobeSample& s : lobe) {
    const glm::dvec3 h = t * s.h.x + b * s.h.y + n * s.h.z;
    const glm::dvec3 l = 2.0 * s.h.z * h - n;
    sum += radiance(sky, l) * s.nDotL;
    weight += s.nDotL;
  }
  return weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
}

}  // namespace

float ggxD(float nDotH, float alpha) { return math::ggxD(nDotH, alpha); }

glm::vec2 hammersley(uint32_t i, uint32_t n) {
  uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return glm::vec2(float(double(i) / double(n)), float(double(bits) * 2.3283064365386963e-10));
}

Status validateEnvironmentOptions(const EnvironmentOptions& o) {
  if (o.size < format::kEnvironmentMinSize || o.size > format::kEnvironmentMaxSize || (o.size & (o.size - 1)) != 0) {
    return makeError("environment size " + str(o.size) + " is not a power of two in " +
                     str(format::kEnvironmentMinSize) + ".." + str(format::kEnvironmentMaxSize));
  }
  if (o.roughness.empty() || o.roughness.size() > format::kEnvironmentMaxLevels) {
    return makeError("environment: " + str(o.roughness.size()) + " roughness levels, need 1.." +
                     str(format::kEnvironmentMaxLevels));
  }
  for (size_t k = 0; k < o.roughness.size(); ++k) {
    const float r = o.roughness[k];
    if (!(r >= 0.0f && r <= 1.0f) || (k == 0 && r != 0.0f) || (k > 0 && !(r > o.roughness[k - 1]))) {
      return makeError("environment roughness[" + str(k) + "] = " + std::to_string(r) +
                       ": the levels must ascend in [0, 1] from 0");
    }
  }
  if (o.ggxSamples < 1 || o.ggxSamples > (1u << 20)) {
    return makeError("environment GGX samples " + str(o.ggxSamples) + " outside 1..1048576");
  }
  if (o.supersamples < 1 || o.supersamples > 64) {
    return makeError("environment supersamples " + str(o.supersamples) + " outside 1..64");
  }
  return {};
}

namespace {

template <class Source>
Result<std::vector<glm::vec3>> prefilter(const Source& sky, const EnvironmentOptions& o) {
  if (auto st = validateEnvironmentOptions(o); !st) return st.error();
  const uint32_t s = o.size;
  const auto levels = static_cast<uint32_t>(o.roughness.size());
  std::vector<std::vector<LobeSample>> lobes(levels);
  for (uint32_t k = 1; k < levels; ++k) lobes[k] = lobeSamples(o.roughness[k], o.ggxSamples);
  std::vector<glm::vec3> out(size_t{s} * s * levels);
  // One job per image row; every texel is computed alone, so any thread count gives the same bytes.
  cook::parallelFor(size_t{s} * levels, 1, o.threads, [&](size_t begin, size_t end) {
    for (uint32_t row = uint32_t(begin); row < uint32_t(end); ++row) {
      const uint32_t k = row / s, j = row % s;
      for (uint32_t i = 0; i < s; ++i) {
        glm::vec3& dst = out[size_t{row} * s + i];
        if (k < o.levelNeeded.size() && !o.levelNeeded[k]) {
          dst = glm::vec3(0.0f);
        } else if (k == 0 || o.roughness[k] == 0.0f) {
          dst = mirrorTexel(sky, i, j, s, o.supersamples);
        } else {
          dst = lobeTexel(sky, math::environmentTexelDirection(i, j, s), lobes[k]);
        }
      }
    }
  });
  return out;
}

}  // namespace

Result<std::vector<glm::vec3>> prefilterSkyRadiance(const cook::Sky& sky, const EnvironmentOptions& o) {
  return prefilter([&sky](const glm::vec3& d) { return cook::skyRadiance(sky, d); }, o);
}

// Solid angle of texel (i, j) of an octahedral level of side s (8 × 8 small quads).
static double texelSolidAngle(uint32_t i, uint32_t j, uint32_t s) {
  constexpr int kSub = 8;
  auto dir = [&](double x, double y) {
    return glm::dvec3(math::octDecode(glm::vec2(float(x / double(s) * 2.0 - 1.0), float(y / double(s) * 2.0 - 1.0))));
  };
  double sum = 0.0;
  for (int b = 0; b < kSub; ++b)
    for (int a = 0; a < kSub; ++a) {
      const double x0 = double(i) + double(a) / kSub, x1 = double(i) + double(a + 1) / kSub;
      const double y0 = double(j) + double(b) / kSub, y1 = double(j) + double(b + 1) / kSub;
      const glm::dvec3 p00 = dir(x0, y0), p10 = dir(x1, y0), p01 = dir(x0, y1), p11 = dir(x1, y1);
      sum += 0.5 * glm::length(glm::cross(p11 - p00, p01 - p10));
    }
  return sum;
}

Result<std::vector<glm::vec3>> prefilterRadiance(const RadianceOfDirection& source, const EnvironmentOptions& o,
                                                 const std::vector<DeltaLight>& deltas) {
  // No source: the deltas alone (the estimator would average zeros).
  auto out = source ? prefilter(source, o) : Result<std::vector<glm::vec3>>(std::vector<glm::vec3>());
  if (!out) return out;
  if (!source) {
    if (auto st = validateEnvironmentOptions(o); !st) return st.error();
    out->assign(size_t{o.size} * o.size * o.roughness.size(), glm::vec3(0.0f));
  }
  if (deltas.empty()) return out;
  const uint32_t s = o.size;
  std::vector<double> solidAngle(size_t{s} * s);
  cook::parallelFor(size_t{s}, 1, o.threads, [&](size_t begin, size_t end) {
    for (uint32_t j = uint32_t(begin); j < uint32_t(end); ++j)
      for (uint32_t i = 0; i < s; ++i) solidAngle[size_t{j} * s + i] = texelSolidAngle(i, j, s);
  });
  for (uint32_t k = 0; k < uint32_t(o.roughness.size()); ++k) {
    if (k < o.levelNeeded.size() && !o.levelNeeded[k]) continue;
    glm::vec3* level = &(*out)[size_t{k} * s * s];
    if (k == 0 || o.roughness[k] == 0.0f) {
      for (const DeltaLight& d : deltas) {
        const glm::vec2 p = math::octEncode(d.direction);
        const uint32_t i = uint32_t(std::clamp(int((p.x * 0.5f + 0.5f) * float(s)), 0, int(s) - 1));
        const uint32_t j = uint32_t(std::clamp(int((p.y * 0.5f + 0.5f) * float(s)), 0, int(s) - 1));
        level[size_t{j} * s + i] += d.irradiance / float(solidAngle[size_t{j} * s + i]);
      }
      continue;
    }
    // The lobe at least two texels wide (alpha ≥ 2/size), and its texels normalised to hold the
    // delta's irradiance exactly (Σ P·Ω = E: the continuous lobe's integral over r is E at
    // every roughness, E·(n·l)/π at roughness 1), so that no level gains or loses the light to
    // where the lobe falls between texel centres.
    const float alpha = std::max(o.roughness[k] * o.roughness[k], 2.0f / float(s));
    for (const DeltaLight& d : deltas) {
      std::vector<double> weight(size_t{s} * s, 0.0);
      double sum = 0.0;
      for (uint32_t j = 0; j < s; ++j)
        for (uint32_t i = 0; i < s; ++i) {
          const glm::vec3 n = math::environmentTexelDirection(i, j, s);
          const float nl = glm::dot(n, d.direction);
          if (!(nl > 0.0f)) continue;
          const glm::vec3 h = glm::normalize(n + d.direction);
          const double w = double(nl) * double(math::ggxD(glm::dot(n, h), alpha));
          weight[size_t{j} * s + i] = w;
          sum += w * solidAngle[size_t{j} * s + i];
        }
      if (!(sum > 0.0)) continue;
      for (size_t t = 0; t < weight.size(); ++t) level[t] += d.irradiance * float(weight[t] / sum);
    }
  }
  return out;
}

format::Environment encodeEnvironment(const std::vector<glm::vec3>& radianceOf, const EnvironmentOptions& o) {
  float peak = 0.0f;
  for (const glm::vec3& c : radianceOf) peak = std::max({peak, c.r, c.g, c.b});
  format::Environment env;
  env.size = o.size;
  env.levelCount = static_cast<uint32_t>(o.roughness.size());
  env.roughness = o.roughness;
  env.rgbmRange = math::rgbmRangeFor(peak);
  env.rgba.resize(radianceOf.size() * 4);
  for (size_t t = 0; t < radianceOf.size(); ++t) math::encodeRgbm(radianceOf[t], env.rgbmRange, &env.rgba[t * 4]);
  return env;
}

Result<format::Environment> prefilterSky(const cook::Sky& sky, const EnvironmentOptions& o) {
  auto radianceOf = prefilterSkyRadiance(sky, o);
  if (!radianceOf) return radianceOf.error();
  return encodeEnvironment(*radianceOf, o);
}

}  // namespace glim::envmap
