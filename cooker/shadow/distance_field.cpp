#include "cooker/shadow/distance_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "cooker/parallel/parallel_for.h"
#include "cooker/report/image_file.h"
#include "runtime/math/static_shadow.h"

namespace glim::cook {
namespace {

constexpr uint8_t kShadowed = 0, kLit = 1, kHidden = 2;

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? std::string("scene") : std::filesystem::path(scene.sourcePath).filename().string();
}

// A texel's DF square: centre, normal and the in-plane axes (a fixed function of the normal).
struct Square {
  glm::vec3 centre, normal, t1, t2;
};

Square squareOf(const LightmapTexel& t) {
  Square s;
  s.centre = t.position;
  s.normal = t.normal != glm::vec3(0.0f) ? t.normal : t.geometricNormal;
  if (s.normal == glm::vec3(0.0f)) s.normal = glm::vec3(0, 1, 0);
  const glm::vec3 helper = std::fabs(s.normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  s.t1 = glm::normalize(glm::cross(helper, s.normal));
  s.t2 = glm::cross(s.normal, s.t1);
  return s;
}

// Tests world points against the sun: 1 = lit. The normal offsets ray origins off their surface.
class SunTest {
 public:
  SunTest(const ShadowMap* map, const RadianceCapture* capture, glm::vec3 toSun, const DistanceFieldOptions& o,
          DistanceFieldStats& stats)
      : map_(map), capture_(capture), toSun_(toSun), o_(o), stats_(stats) {}

  void run(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& normals,
           std::vector<uint8_t>& lit) const {
    lit.resize(points.size());
    if (o_.mode == DistanceFieldOptions::Mode::ShadowMap) {
      parallelFor(points.size(), 4096, o_.threads, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) lit[i] = map_->lit(points[i]) > 0.5f ? kLit : kShadowed;
      });
      stats_.lookups += points.size();
      return;
    }
    std::vector<ShadowRay> rays(points.size());
    for (size_t i = 0; i < points.size(); ++i) rays[i] = {points[i] + normals[i] * o_.normalOffset, toSun_, 1e30f};
    std::vector<uint8_t> blocked = capture_->occluded(rays, o_.threads);
    for (size_t i = 0; i < points.size(); ++i) lit[i] = blocked[i] ? kShadowed : kLit;
    stats_.rays += rays.size();
  }

 private:
  const ShadowMap* map_;
  const RadianceCapture* capture_;
  glm::vec3 toSun_;
  const DistanceFieldOptions& o_;
  DistanceFieldStats& stats_;
};

// A lit/shadow pair of neighbouring points in a texel's square, in square coordinates (metres).
struct EdgePair {
  size_t texel;       // index into the chunk
  glm::vec2 lit, shadowed;
};

// Distance from the origin (the texel) to the boundary through the edge points: the points are
// joined to every other within 1.5 grid steps (neighbouring crossings along one boundary are at most
// one step apart), and the distance is to the nearest of those segments (or lone points). A straight
// edge becomes a chain of segments across the square, exact up to the bisection; at a corner the chain
// cuts it by a chord at most 1.5 steps long — never an unbounded line through two points.
float boundaryDistance(const std::vector<glm::vec2>& points, float step) {
  float best = std::numeric_limits<float>::infinity();
  const float join = 1.5f * step;
  for (size_t a = 0; a < points.size(); ++a) {
    best = std::min(best, glm::length(points[a]));
    for (size_t b = a + 1; b < points.size(); ++b) {
      const glm::vec2 d = points[b] - points[a];
      const float len2 = glm::dot(d, d);
      if (len2 > join * join || len2 < 1e-12f) continue;
      const float t = std::clamp(-glm::dot(points[a], d) / len2, 0.0f, 1.0f);
      best = std::min(best, glm::length(points[a] + t * d));
    }
  }
  return best;
}

}  // namespace

Result<ShadowDistanceField> bakeShadowDistanceField(const Scene& scene, const TexelSet& texels, const ShadowMap* map,
                                                    const RadianceCapture* capture,
                                                    const DistanceFieldOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string name = sceneName(scene) + ": static shadow: ";
  const PunctualLight* sun = scene.sun();
  if (!sun && !map) return makeError(name + "the scene has no directional light");
  if (options.gridSamples < 4 || options.gridSamples > 16)
    return makeError(name + "grid samples " + std::to_string(options.gridSamples) + " outside 4..16");
  if (!(options.squareSize > 0.0f) || !std::isfinite(options.squareSize))
    return makeError(name + "square size must be a positive number of metres");
  if (options.refineSteps < 0 || options.refineSteps > 16) return makeError(name + "refine steps outside 0..16");
  if (options.mode == DistanceFieldOptions::Mode::ShadowMap && !map)
    return makeError(name + "shadow-map mode needs a shadow map");
  if ((options.mode == DistanceFieldOptions::Mode::Rays || options.clipHiddenSamples) && !capture)
    return makeError(name + "ray mode and sample clipping need a ray-tracing capture");
  const glm::vec3 travel = map ? map->direction : sun->direction;
  if (!(glm::length(travel) > 1e-6f)) return makeError(name + "the sun direction is zero");
  const glm::vec3 toSun = -glm::normalize(travel);

  ShadowDistanceField out;
  out.pageSize = texels.pages.empty() ? 0 : texels.pages[0].size;
  DistanceFieldStats& stats = out.stats;
  const SunTest sunTest(map, capture, toSun, options, stats);
  const int S = options.gridSamples;
  const size_t perTexel = size_t(S) * size_t(S);
  const float half = 0.5f * options.squareSize;
  const float step = options.squareSize / float(S);
  auto gridCoord = [&](int i) { return (float(i) + 0.5f) * step - half; };

  std::vector<std::vector<float>> values(texels.pages.size());
  std::vector<std::vector<uint8_t>> valid(texels.pages.size());
  std::vector<std::pair<size_t, size_t>> order;  // (page, texel) of every valid texel
  for (size_t pg = 0; pg < texels.pages.size(); ++pg) {
    const size_t n = texels.pages[pg].texels.size();
    values[pg].assign(n, 1.0f);
    valid[pg].assign(n, 0);
    for (size_t i = 0; i < n; ++i)
      if (texels.pages[pg].texels[i].valid()) order.emplace_back(pg, i);
  }
  stats.texels = order.size();

  // Chunks of texels bound the per-sample arrays (S² · chunk) to a few MiB that stay in the
  // allocator between chunks (fresh large allocations cost page faults that dominated here).
  constexpr size_t kChunk = 1024;
  std::vector<glm::vec3> points, normals;
  std::vector<uint8_t> state, centreLit, lit;
  std::vector<ShadowRay> rays;
  for (size_t c0 = 0; c0 < order.size(); c0 += kChunk) {
    const size_t count = std::min(kChunk, order.size() - c0);
    std::vector<Square> squares(count);
    for (size_t k = 0; k < count; ++k)
      squares[k] = squareOf(texels.pages[order[c0 + k].first].texels[order[c0 + k].second]);
    auto world = [&](size_t k, glm::vec2 q) { return squares[k].centre + q.x * squares[k].t1 + q.y * squares[k].t2; };

    // Grid points and centres against the sun.
    points.clear();
    normals.clear();
    for (size_t k = 0; k < count; ++k)
      for (int j = 0; j < S; ++j)
        for (int i = 0; i < S; ++i) {
          points.push_back(world(k, {gridCoord(i), gridCoord(j)}));
          normals.push_back(squares[k].normal);
        }
    for (size_t k = 0; k < count; ++k) {
      points.push_back(squares[k].centre);
      normals.push_back(squares[k].normal);
    }
    sunTest.run(points, normals, lit);
    state.assign(lit.begin(), lit.begin() + ptrdiff_t(count * perTexel));
    centreLit.assign(lit.begin() + ptrdiff_t(count * perTexel), lit.end());

    if (options.clipHiddenSamples) {
      rays.resize(count * perTexel);
      for (size_t k = 0; k < count; ++k) {
        const glm::vec3 origin = squares[k].centre + squares[k].normal * options.normalOffset;
        for (size_t s = 0; s < perTexel; ++s) {
          const glm::vec3 target = points[k * perTexel + s] + squares[k].normal * options.normalOffset;
          const glm::vec3 d = target - origin;
          const float len = glm::length(d);
          // A grid point on the centre itself (odd S) sees itself: a zero-length, never-blocked ray.
          rays[k * perTexel + s] = len > 1e-6f ? ShadowRay{origin, d / len, len} : ShadowRay{origin, squares[k].normal, 0.0f};
        }
      }
      std::vector<uint8_t> blocked = capture->occluded(rays, options.threads);
      stats.rays += rays.size();
      for (size_t s = 0; s < blocked.size(); ++s)
        if (blocked[s]) {
          state[s] = kHidden;
          ++stats.hiddenSamples;
        }
    }

    // Lit/shadow neighbour pairs: along grid rows and columns, and the centre with its four nearest.
    std::vector<EdgePair> pairs;
    auto addPair = [&](size_t k, glm::vec2 a, uint8_t sa, glm::vec2 b, uint8_t sb) {
      if (sa == kHidden || sb == kHidden || sa == sb) return;
      pairs.push_back(sa == kLit ? EdgePair{k, a, b} : EdgePair{k, b, a});
    };
    for (size_t k = 0; k < count; ++k) {
      const uint8_t* st = state.data() + k * perTexel;
      for (int j = 0; j < S; ++j)
        for (int i = 0; i < S; ++i) {
          const glm::vec2 q(gridCoord(i), gridCoord(j));
          const uint8_t s = st[j * S + i];
          if (i + 1 < S) addPair(k, q, s, {gridCoord(i + 1), q.y}, st[j * S + i + 1]);
          if (j + 1 < S) addPair(k, q, s, {q.x, gridCoord(j + 1)}, st[(j + 1) * S + i]);
        }
      for (int j = (S - 1) / 2; j <= S / 2; ++j)
        for (int i = (S - 1) / 2; i <= S / 2; ++i)
          addPair(k, glm::vec2(0.0f), centreLit[k], {gridCoord(i), gridCoord(j)}, st[j * S + i]);
    }

    // Bisection: every step tests all pairs' midpoints in one batch.
    for (int r = 0; r < options.refineSteps && !pairs.empty(); ++r) {
      points.resize(pairs.size());
      normals.resize(pairs.size());
      for (size_t p = 0; p < pairs.size(); ++p) {
        points[p] = world(pairs[p].texel, 0.5f * (pairs[p].lit + pairs[p].shadowed));
        normals[p] = squares[pairs[p].texel].normal;
      }
      sunTest.run(points, normals, lit);
      for (size_t p = 0; p < pairs.size(); ++p) {
        const glm::vec2 mid = 0.5f * (pairs[p].lit + pairs[p].shadowed);
        (lit[p] == kLit ? pairs[p].lit : pairs[p].shadowed) = mid;
      }
    }

    // Boundary points per texel (pairs are grouped by texel, in texel order) → signed distance.
    std::vector<glm::vec2> edge;
    size_t p = 0;
    for (size_t k = 0; k < count; ++k) {
      edge.clear();
      for (; p < pairs.size() && pairs[p].texel == k; ++p) edge.push_back(0.5f * (pairs[p].lit + pairs[p].shadowed));
      const float d = boundaryDistance(edge, step);
      if (!edge.empty()) ++stats.edgeTexels;
      const float signedDistance = centreLit[k] == kLit ? d : -d;
      const auto [pg, i] = order[c0 + k];
      values[pg][i] = math::encodeShadowDistance(signedDistance, half);
      valid[pg][i] = 1;
    }
  }

  out.pages.resize(texels.pages.size());
  for (size_t pg = 0; pg < texels.pages.size(); ++pg) {
    dilate(values[pg], valid[pg], texels.pages[pg].size, options.dilationPasses, options.threads);
    out.pages[pg].resize(values[pg].size());
    for (size_t i = 0; i < values[pg].size(); ++i)
      out.pages[pg][i] = valid[pg][i] ? math::quantiseShadowDf(values[pg][i]) : uint8_t(255);  // unreached: lit
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

Status writeShadowDfPngs(const std::string& dir, const ShadowDistanceField& df) {
  std::error_code ec;
  for (size_t pg = 0; pg < df.pages.size(); ++pg) {
    const std::string pageDir = dir + "/page" + std::to_string(pg);
    std::filesystem::create_directories(pageDir, ec);
    if (ec) return makeError(pageDir + ": cannot create: " + ec.message());
    if (auto s = writePng(pageDir + "/shadow_df.png", df.pageSize, df.pageSize, 1, df.pages[pg]); !s) return s;
  }
  return {};
}

}  // namespace glim::cook
