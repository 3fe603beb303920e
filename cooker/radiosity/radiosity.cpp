#include "cooker/radiosity/radiosity.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>

#include "cooker/capture/surface_radiance.h"
#include "cooker/parallel/parallel_for.h"
#include "cooker/radiosity/bounce_convergence.h"
#include "cooker/radiosity/direct_light.h"
#include "cooker/radiosity/metal_environment.h"
#include "cooker/radiosity/sky.h"
#include "cooker/radiosity/surface_material.h"
#include "cooker/texels/page_buffer.h"
#include "runtime/math/brdf.h"
#include "runtime/math/color.h"
#include "runtime/math/environment.h"

namespace glim::cook {

namespace {

constexpr float kInvPi = 0.318309886183790672f;

// Texels per chunk of the parallel loops over bake points (cooker/parallel/parallel_for.h).
constexpr size_t kPointChunk = 4096;

// The bake points: valid lightmap texels, then vertices of static meshes without a lightmap.
struct BakePoints {
  std::vector<CapturePoint> points;
  std::vector<glm::vec3> normals;      // where irradiance is evaluated (shading normal)
  std::vector<SurfaceMaterial> materials;
  std::vector<int> instanceOf;         // the scene instance of every point (the tail's groups)
  // Texel points: (page, texel) of point i < texelCount.
  std::vector<std::pair<int, size_t>> texelOf;
  size_t texelCount = 0;
  // Vertex points: vertexBase[instance][primitive] = index of its vertex 0 in `points`, or -1.
  std::vector<std::vector<long>> vertexBase;
  // [page][texel] -> point index, -1 where the texel is not valid (interpolation's neighbours).
  std::vector<std::vector<long>> pointOfTexel;
  std::vector<float> texelSpacing;  // texel points: metres between neighbouring texels (1 / achieved density)
  std::vector<uint8_t> metal;       // with metals: 1 where the point's primitive is metallic; empty without
};

BakePoints gatherPoints(const Scene& scene, const AtlasLayout& atlas, const TexelSet& texels, int threads,
                        const MetalEnvironments* metals) {
  BakePoints b;
  b.pointOfTexel.resize(texels.pages.size());
  for (size_t pg = 0; pg < texels.pages.size(); ++pg) {
    const TexelPage& page = texels.pages[pg];
    assignPageBuffer(b.pointOfTexel[pg], page.texels.size(), -1L);
    for (size_t i = 0; i < page.texels.size(); ++i) {
      const LightmapTexel& t = page.texels[i];
      if (!t.valid()) continue;
      b.pointOfTexel[pg][i] = long(b.points.size());
      const int entry = atlas.entryOfInstance[size_t(t.instance)];
      const float density = entry >= 0 ? atlas.entries[size_t(entry)].texelsPerMeter : 0.0f;
      b.texelSpacing.push_back(density > 0.0f ? 1.0f / density : 0.0f);
      b.points.push_back({t.position, t.geometricNormal, false});
      b.normals.push_back(t.normal);
      b.instanceOf.push_back(t.instance);
      b.texelOf.emplace_back(int(pg), i);
    }
  }
  b.texelCount = b.points.size();
  b.materials.resize(b.texelCount);
  parallelFor(b.texelCount, kPointChunk, threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const LightmapTexel& t = texels.pages[size_t(b.texelOf[i].first)].texels[b.texelOf[i].second];
      b.materials[i] = surfaceMaterialAt(scene, scene.instances[size_t(t.instance)].mesh, t.primitive, t.triangle,
                                         t.barycentric);
    }
  });
  b.vertexBase.resize(scene.instances.size());
  for (size_t ii = 0; ii < scene.instances.size(); ++ii) {
    const Instance& inst = scene.instances[ii];
    if (inst.dynamic || inst.mesh < 0 || atlas.entryOfInstance[ii] >= 0) continue;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(inst.transform)));
    b.vertexBase[ii].assign(mesh.primitives.size(), -1);
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const Primitive& prim = mesh.primitives[pi];
      // Vertex normals: the file's, or area-weighted face normals.
      std::vector<glm::vec3> n(prim.positions.size(), glm::vec3(0.0f));
      if (prim.normals.size() == prim.positions.size()) {
        n = prim.normals;
      } else {
        for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
          const glm::vec3 &a = prim.positions[prim.indices[t]], &c1 = prim.positions[prim.indices[t + 1]],
                          &c2 = prim.positions[prim.indices[t + 2]];
          glm::vec3 fn = glm::cross(c1 - a, c2 - a);
          for (int k = 0; k < 3; ++k) n[prim.indices[t + size_t(k)]] += fn;
        }
      }
      b.vertexBase[ii][pi] = long(b.points.size());
      for (size_t v = 0; v < prim.positions.size(); ++v) {
        glm::vec3 wn = normalMatrix * n[v];
        float len = glm::length(wn);
        wn = len > 0.0f ? wn / len : glm::vec3(0.0f, 1.0f, 0.0f);
        b.points.push_back({glm::vec3(inst.transform * glm::vec4(prim.positions[v], 1.0f)), wn, false});
        b.normals.push_back(wn);
        b.instanceOf.push_back(int(ii));
        b.materials.push_back(surfaceMaterialAtVertex(scene, inst.mesh, int(pi), uint32_t(v)));
      }
    }
  }
  // Each point's jitter is seeded by its place in this list, whichever batch captures it.
  for (size_t i = 0; i < b.points.size(); ++i) b.points[i].sampleKey = uint64_t(i);
  // Metals reflected specularly (RadiosityOptions::metals): their diffuse part is base × (1 − metallic).
  if (metals) b.metal.assign(b.points.size(), 0);
  if (metals)
    for (size_t i = 0; i < b.points.size(); ++i) {
      const int primitive = i < b.texelCount ? texels.pages[size_t(b.texelOf[i].first)].texels[b.texelOf[i].second].primitive
                                             : -1;
      bool metal = false;
      if (i < b.texelCount) {
        metal = metals->metallic(b.instanceOf[i], primitive);
      } else {
        const auto& bases = b.vertexBase[size_t(b.instanceOf[i])];
        for (size_t pi = 0; pi < bases.size(); ++pi)
          if (bases[pi] >= 0 && long(i) >= bases[pi]) metal = metals->metallic(b.instanceOf[i], int(pi));
      }
      if (!metal) continue;
      b.metal[i] = 1;
      b.materials[i].albedo = math::diffuseAlbedo(b.materials[i].albedo, b.materials[i].metallic);
    }
  return b;
}

// Can texel point i take the mean of the points at `corners` (page coordinates)? Only
// inside one chart — same instance, every neighbour a valid texel whose position and
// normals continue the surface — and when their SH agree within the threshold.
enum class Refine { No, Geometry, Value };  // interpolate; capture: chart edge or hole; capture: neighbours disagree

struct InterpolationRules {
  float threshold = 0.0f;
  double floorL0 = 0.0;
  // RadiosityOptions::linearInterpolationTest: where every pair of the set has its two outer
  // points 3 steps out in the chart, test that the 4 points lie on a line instead of the spread.
  bool linearTest = false;
};

// The point of the texel at page coordinates c when it continues texel point i's chart (same
// instance, normals within ~25°, at most 1.5 × the nominal distance away); -1 otherwise.
long chartNeighbour(const BakePoints& b, const TexelSet& texels, size_t i, glm::ivec2 c) {
  const auto [pg, ti] = b.texelOf[i];
  const TexelPage& page = texels.pages[size_t(pg)];
  if (c.x < 0 || c.y < 0 || c.x >= page.size || c.y >= page.size) return -1;
  const size_t ci = size_t(c.y) * size_t(page.size) + size_t(c.x);
  const long j = b.pointOfTexel[size_t(pg)][ci];
  if (j < 0) return -1;  // a hole or the chart's edge
  const LightmapTexel& t = page.texels[ti];
  const LightmapTexel& n = page.texels[ci];
  if (n.instance != t.instance) return -1;
  if (glm::dot(n.geometricNormal, t.geometricNormal) < 0.9f || glm::dot(n.normal, t.normal) < 0.9f) return -1;
  const glm::ivec2 d = c - glm::ivec2(int(ti % size_t(page.size)), int(ti / size_t(page.size)));
  const float nominal = b.texelSpacing[i] * std::sqrt(float(d.x * d.x + d.y * d.y));
  if (glm::length(n.position - t.position) > 1.5f * nominal) return -1;  // another chart, folded UVs
  return j;
}

Refine canInterpolate(const BakePoints& b, const TexelSet& texels, const std::vector<math::Sh1Rgb>& sh, size_t i,
                      const glm::ivec2* corners, int count, int step, const InterpolationRules& rules) {
  const auto [pg, ti] = b.texelOf[i];
  const TexelPage& page = texels.pages[size_t(pg)];
  const LightmapTexel& t = page.texels[ti];
  const float spacing = b.texelSpacing[i];
  if (!(rules.threshold > 0.0f)) return Refine::Value;
  if (!(spacing > 0.0f)) return Refine::Geometry;
  glm::vec3 mid(0.0f);
  std::array<float, 4> lo{}, hi{};
  std::array<long, 4> at{};
  double meanL0 = 0.0;
  for (int k = 0; k < count; ++k) {
    const long j = chartNeighbour(b, texels, i, corners[k]);
    if (j < 0) return Refine::Geometry;
    at[size_t(k)] = j;
    mid += texels.pages[size_t(pg)].texels[size_t(corners[k].y) * size_t(page.size) + size_t(corners[k].x)].position;
    for (int c4 = 0; c4 < 4; ++c4) {
      const float l = math::luma(sh[size_t(j)].c[size_t(c4)]);
      lo[size_t(c4)] = k == 0 ? l : std::min(lo[size_t(c4)], l);
      hi[size_t(c4)] = k == 0 ? l : std::max(hi[size_t(c4)], l);
    }
    meanL0 += double(math::luma(sh[size_t(j)].c[0]));
  }
  // The texel must lie where its neighbours' midpoint is: the chart continues across it.
  if (glm::length(mid / float(count) - t.position) > 0.25f * spacing * float(step)) return Refine::Geometry;
  const double ref = std::max(meanL0 / count, rules.floorL0);
  if (rules.linearTest && (count == 2 || count == 4)) {
    // Pairs through the texel: (0, 1) for 2; the diagonals (0, 3) and (1, 2) of the 4 corners.
    const int pairs = count == 2 ? 1 : 2;
    const int pairA[2] = {0, 1}, pairB[2] = {count == 2 ? 1 : 3, 2};
    const glm::ivec2 p(int(ti % size_t(page.size)), int(ti / size_t(page.size)));
    std::array<std::array<long, 4>, 2> line{};
    bool all = true;
    for (int q = 0; q < pairs && all; ++q) {
      const glm::ivec2 d = corners[pairB[q]] - p;  // the pair is p − d, p + d
      const long outA = chartNeighbour(b, texels, i, p - 3 * d), outB = chartNeighbour(b, texels, i, p + 3 * d);
      all = outA >= 0 && outB >= 0;
      line[size_t(q)] = {outA, at[size_t(pairA[q])], at[size_t(pairB[q])], outB};
    }
    if (all) {
      // Least-squares line through the 4 points at x = −3, −1, 1, 3; every residual below
      // threshold/2 × L0 (a step between the pair leaves 0.3 of its height, a gradient none).
      const double limit = 0.5 * double(rules.threshold) * ref;
      for (int q = 0; q < pairs; ++q)
        for (int c4 = 0; c4 < 4; ++c4) {
          double f[4];
          for (int k = 0; k < 4; ++k) f[k] = double(math::luma(sh[size_t(line[size_t(q)][size_t(k)])].c[size_t(c4)]));
          const double m = 0.25 * (f[0] + f[1] + f[2] + f[3]), slope = (-3.0 * f[0] - f[1] + f[2] + 3.0 * f[3]) / 20.0;
          const double x[4] = {-3.0, -1.0, 1.0, 3.0};
          for (int k = 0; k < 4; ++k)
            if (!(std::abs(f[k] - m - slope * x[k]) < limit)) return Refine::Value;
        }
      return Refine::No;
    }
  }
  for (int c4 = 0; c4 < 4; ++c4)
    if (!(double(hi[size_t(c4)] - lo[size_t(c4)]) < double(rules.threshold) * ref)) return Refine::Value;
  return Refine::No;
}

struct AdaptiveResult {
  std::vector<math::Sh1Rgb> sh;
  std::vector<uint8_t> capturedPoint;  // per point: 1 = captured, 0 = interpolated
  uint64_t rays = 0;
  size_t captured = 0, interpolated = 0;
  size_t refinedAtEdges = 0, refinedByValue = 0;
  size_t earlyStops = 0;
};

struct InterpolationSettings {
  int passes = 0;
  float threshold = 0.0f;
  bool oneSided = false;
  bool linearTest = false;  // RadiosityOptions::linearInterpolationTest
};

// Captures every bake point, or (interpolation on) the coarse grid of every page and then,
// level by level, only the texels whose neighbours disagree or belong to another chart.
// Every decision reads values of coarser levels only, so the result depends neither on
// the thread count nor on the order of texels within a level.
AdaptiveResult captureAdaptive(const RadianceCapture& capture, const BakePoints& b, const TexelSet& texels,
                               const RadianceFn& shader, const CaptureOptions& co, const InterpolationSettings& is) {
  const int passes = is.passes;
  const float threshold = is.threshold;
  const bool oneSided = is.oneSided;
  AdaptiveResult out;
  if (passes <= 0) {
    CaptureResult r = capture.capture(b.points, shader, co);
    out.sh = std::move(r.sh);
    out.capturedPoint.assign(out.sh.size(), 1);
    out.rays = r.stats.rays;
    out.earlyStops = size_t(r.stats.earlyStops);
    out.captured = b.points.size();
    return out;
  }
  assignPageBuffer(out.sh, b.points.size(), math::Sh1Rgb{});
  out.capturedPoint.assign(b.points.size(), 0);
  std::vector<size_t> batch;
  size_t doneBefore = 0;
  auto runBatch = [&]() {
    if (batch.empty()) return;
    std::vector<CapturePoint> pts;
    pts.reserve(batch.size());
    for (size_t i : batch) pts.push_back(b.points[i]);
    CaptureOptions bo = co;
    if (co.progress)
      bo.progress = [&](size_t done, size_t) { co.progress(std::min(b.points.size(), doneBefore + done), b.points.size()); };
    CaptureResult r = capture.capture(pts, shader, bo);
    for (size_t k = 0; k < batch.size(); ++k) {
      out.sh[batch[k]] = r.sh[k];
      out.capturedPoint[batch[k]] = 1;
    }
    out.rays += r.stats.rays;
    out.earlyStops += size_t(r.stats.earlyStops);
    out.captured += batch.size();
    doneBefore += batch.size();
    batch.clear();
  };
  const int coarse = 1 << std::min(passes, 16);
  auto coords = [&](size_t i) {
    const auto& [pg, ti] = b.texelOf[i];
    const size_t size = size_t(texels.pages[size_t(pg)].size);
    return glm::ivec2(int(ti % size), int(ti / size));
  };
  for (size_t i = 0; i < b.points.size(); ++i) {
    if (i >= b.texelCount) {
      batch.push_back(i);  // vertex points: always captured
      continue;
    }
    const glm::ivec2 p = coords(i);
    if (p.x % coarse == 0 && p.y % coarse == 0) batch.push_back(i);
  }
  runBatch();
  double meanL0 = 0.0;
  size_t coarseTexels = 0;
  for (size_t i = 0; i < b.texelCount; ++i) {
    const glm::ivec2 p = coords(i);
    if (p.x % coarse || p.y % coarse) continue;
    meanL0 += double(math::luma(out.sh[i].c[0]));
    ++coarseTexels;
  }
  // Dark texels compare against a small share of the pass's mean instead of their own ~0.
  const double floorL0 = coarseTexels ? 1e-3 * meanL0 / double(coarseTexels) : 0.0;
  // Without one-sided interpolation a level is one phase (centres and edge texels together,
  // both from the coarser grid); with it, two: the centres, then the edge texels, which may
  // also take the centres just done along the other axis.
  struct Choice {
    size_t point;
    std::array<glm::ivec2, 4> corners;
    int count;
  };
  InterpolationRules rules;
  rules.threshold = threshold;
  rules.floorL0 = floorL0;
  rules.linearTest = is.linearTest;
  for (int step = coarse / 2; step >= 1; step /= 2) {
    for (int phase = oneSided ? 1 : 0; phase <= (oneSided ? 2 : 0); ++phase) {
      // Decided in parallel over contiguous texel ranges, merged in texel order.
      struct Decisions {
        std::vector<Choice> interpolate;
        std::vector<size_t> capture;
        size_t atEdges = 0, byValue = 0;
      };
      const std::vector<Decisions> parts = mapChunks(b.texelCount, kPointChunk, co.threads, [&](size_t begin, size_t end) {
        Decisions d;
        for (size_t i = begin; i < end; ++i) {
          const glm::ivec2 p = coords(i);
          if (p.x % step || p.y % step) continue;
          const bool oddX = (p.x / step) % 2 != 0, oddY = (p.y / step) % 2 != 0;
          if (!oddX && !oddY) continue;  // on the coarser grid: done
          const bool centre = oddX && oddY;
          if ((phase == 1 && !centre) || (phase == 2 && centre)) continue;
          // Candidate neighbour sets, the full one first.
          std::array<std::array<glm::ivec2, 4>, 3> sets{};
          std::array<int, 3> counts{};
          int candidates = 0;
          if (centre) {
            int count = 0;
            for (int dy : {-step, step})
              for (int dx : {-step, step}) sets[0][size_t(count++)] = p + glm::ivec2(dx, dy);
            counts[0] = count;
            candidates = 1;
            if (oneSided) {
              sets[1][0] = p + glm::ivec2(-step, -step);
              sets[1][1] = p + glm::ivec2(step, step);
              sets[2][0] = p + glm::ivec2(step, -step);
              sets[2][1] = p + glm::ivec2(-step, step);
              counts[1] = counts[2] = 2;
              candidates = 3;
            }
          } else {
            const glm::ivec2 along = oddX ? glm::ivec2(step, 0) : glm::ivec2(0, step);
            const glm::ivec2 across = oddX ? glm::ivec2(0, step) : glm::ivec2(step, 0);
            sets[0][0] = p - along;
            sets[0][1] = p + along;
            counts[0] = 2;
            candidates = 1;
            if (oneSided) {
              sets[1][0] = p - across;
              sets[1][1] = p + across;
              counts[1] = 2;
              candidates = 2;
            }
          }
          Refine why = Refine::Geometry;
          int chosen = -1;
          for (int s = 0; s < candidates && chosen < 0; ++s) {
            const Refine r = canInterpolate(b, texels, out.sh, i, sets[size_t(s)].data(), counts[size_t(s)], step, rules);
            if (r == Refine::No) {
              chosen = s;
            } else if (r == Refine::Value) {
              why = r;  // neighbours that are there but disagree: capture
              break;    // (the other pairs are only for neighbours that are missing)
            }
          }
          if (chosen >= 0) {
            d.interpolate.push_back({i, sets[size_t(chosen)], counts[size_t(chosen)]});
          } else {
            d.capture.push_back(i);
            ++(why == Refine::Geometry ? d.atEdges : d.byValue);
          }
        }
        return d;
      });
      std::vector<Choice> interpolate;
      for (const Decisions& d : parts) {
        interpolate.insert(interpolate.end(), d.interpolate.begin(), d.interpolate.end());
        batch.insert(batch.end(), d.capture.begin(), d.capture.end());
        out.refinedAtEdges += d.atEdges;
        out.refinedByValue += d.byValue;
      }
      // Means are written after every decision of this phase: decisions read earlier phases only.
      for (const Choice& ch : interpolate) {
        const size_t pg = size_t(b.texelOf[ch.point].first);
        const int size = texels.pages[pg].size;
        math::Sh1Rgb sum;
        for (int k = 0; k < ch.count; ++k) {
          const glm::ivec2 c = ch.corners[size_t(k)];
          sum += out.sh[size_t(b.pointOfTexel[pg][size_t(c.y) * size_t(size) + size_t(c.x)])];
        }
        out.sh[ch.point] = sum * (1.0f / float(ch.count));
      }
      out.interpolated += interpolate.size();
      runBatch();
    }
  }
  return out;
}

// Outgoing radiance of every bake point, laid out for lookups at ray hits.
struct RadianceField {
  int pageSize = 0;
  std::vector<std::vector<glm::vec3>> pages;  // dilated lightmap-resolution Lo
  std::vector<glm::vec3> perPoint;            // Lo per bake point (vertex points are read from here)
};

RadianceField makeField(const BakePoints& b, const std::vector<glm::vec3>& lo, int pageCount, int pageSize,
                        int dilationPasses, int threads) {
  RadianceField f;
  f.pageSize = pageSize;
  f.perPoint = lo;
  f.pages.resize(size_t(pageCount));
  for (auto& page : f.pages) assignPageBuffer(page, size_t(pageSize) * size_t(pageSize), glm::vec3(0.0f));
  std::vector<std::vector<uint8_t>> valid(size_t(pageCount), std::vector<uint8_t>(size_t(pageSize) * size_t(pageSize), 0));
  for (size_t i = 0; i < b.texelCount; ++i) {
    f.pages[size_t(b.texelOf[i].first)][b.texelOf[i].second] = lo[i];
    valid[size_t(b.texelOf[i].first)][b.texelOf[i].second] = 1;
  }
  for (size_t pg = 0; pg < f.pages.size(); ++pg) dilate(f.pages[pg], valid[pg], pageSize, dilationPasses, threads);
  return f;
}

// What a ray sees at a hit: the sky or a shape light (when the pass sees emitters), or the
// outgoing radiance of the surface it hit, read from the field. With `metals`, a metallic
// surface's field holds only its diffuse part (and, in pass 1, its emission), and the hit adds
// its specular reflection of the environment the metal saw in the previous pass
// (metalRadiance); `finalLighting` reads the sum of every pass's environment instead and adds
// the metal's emission, which its final field leaves out.
class HitShader {
 public:
  HitShader(const Scene& scene, const AtlasLayout& atlas, const BakePoints& points, const RadianceField& field,
            bool emitters, const MetalEnvironments* metals = nullptr, bool finalLighting = false)
      : scene_(scene), atlas_(atlas), points_(points), field_(field), emitters_(emitters), metals_(metals),
        final_(finalLighting) {}

  glm::vec3 operator()(const SurfaceHit& hit, const glm::vec3& dir) const {
    switch (hit.kind) {
      case SurfaceHit::Kind::Miss: return emitters_ ? skyRadiance(scene_.sky, dir) : glm::vec3(0.0f);
      case SurfaceHit::Kind::ShapeLight:
        return emitters_ ? scene_.shapeLights[size_t(hit.shapeLight)].radiance : glm::vec3(0.0f);
      case SurfaceHit::Kind::Mesh: break;
    }
    const Instance& inst = scene_.instances[size_t(hit.instance)];
    const Primitive& prim = scene_.meshes[size_t(inst.mesh)].primitives[size_t(hit.primitive)];
    if (hit.backFace && !(prim.material >= 0 && scene_.materials[size_t(prim.material)].doubleSided))
      return glm::vec3(0.0f);  // the inside of a closed mesh: no light
    const uint32_t* idx = &prim.indices[size_t(hit.triangle) * 3];
    const float w0 = 1.0f - hit.barycentric.x - hit.barycentric.y, w1 = hit.barycentric.x, w2 = hit.barycentric.y;
    if (metals_ && metals_->metallic(hit.instance, hit.primitive))
      return metalRadiance(hit, dir, inst, prim, idx, glm::vec3(w0, w1, w2));
    return fieldAt(hit, prim, idx, w0, w1, w2);
  }

 private:
  glm::vec3 fieldAt(const SurfaceHit& hit, const Primitive& prim, const uint32_t* idx, float w0, float w1, float w2) const {
    int entry = atlas_.entryOfInstance[size_t(hit.instance)];
    if (entry >= 0) {
      const AtlasEntry& e = atlas_.entries[size_t(entry)];
      glm::vec2 uv = w0 * prim.uv1[idx[0]] + w1 * prim.uv1[idx[1]] + w2 * prim.uv1[idx[2]];
      return bilinear(field_.pages[size_t(e.page)], (uv * e.scale + e.offset) * float(field_.pageSize) - 0.5f);
    }
    long base = points_.vertexBase[size_t(hit.instance)].empty() ? -1 : points_.vertexBase[size_t(hit.instance)][size_t(hit.primitive)];
    if (base < 0) return glm::vec3(0.0f);
    const auto& lo = field_.perPoint;
    return w0 * lo[size_t(base) + idx[0]] + w1 * lo[size_t(base) + idx[1]] + w2 * lo[size_t(base) + idx[2]];
  }

  // A metal seen along dir: its diffuse part (the field) × (1 − specular albedo), plus the
  // split-sum specular, F0·A + B (math::envBrdfApprox, as the runtime shades), × the
  // prefiltered environment along the specular dominant direction at the hit's roughness.
  // Per channel diffuse·(1 − s) + s ≤ 1: the hit never reflects more than it receives.
  glm::vec3 metalRadiance(const SurfaceHit& hit, const glm::vec3& dir, const Instance& inst, const Primitive& prim,
                          const uint32_t* idx, const glm::vec3& w) const {
    const glm::vec3 diffuse = fieldAt(hit, prim, idx, w.x, w.y, w.z);
    const int grid = metals_->gridOf(hit.instance);
    if (!final_ && !metals_->hasCurrent()) return diffuse;  // pass 1: emission only, nothing reflected yet
    const SurfaceMaterial m = surfaceMaterialAt(scene_, inst.mesh, hit.primitive, hit.triangle, w);
    glm::vec3 n = hit.geometricNormal;
    if (prim.normals.size() == prim.positions.size()) {
      const glm::vec3 ns = glm::transpose(glm::inverse(glm::mat3(inst.transform))) *
                           (w.x * prim.normals[idx[0]] + w.y * prim.normals[idx[1]] + w.z * prim.normals[idx[2]]);
      const float len = glm::length(ns);
      if (len > 0.0f && glm::dot(ns, hit.geometricNormal) > 0.0f) n = ns / len;
    }
    if (hit.backFace) n = -n;  // a double-sided metal seen from behind
    const float nv = std::clamp(-glm::dot(n, dir), 0.0f, 1.0f);
    const glm::vec2 ab = math::envBrdfApprox(nv, m.roughness);
    const glm::vec3 spec =
        glm::clamp(math::specularF0(m.albedo, m.metallic) * ab.x + ab.y, glm::vec3(0.0f), glm::vec3(1.0f));
    const glm::vec3 r = math::specularDominantDirection(n, glm::reflect(dir, n), m.roughness);
    glm::vec3 out = diffuse * (glm::vec3(1.0f) - spec) + spec * metals_->reflected(grid, hit.position, r, m.roughness, final_);
    if (final_) out += m.emission;
    return out;
  }

  glm::vec3 bilinear(const std::vector<glm::vec3>& page, glm::vec2 p) const {
    const int n = field_.pageSize;
    float fx = std::floor(p.x), fy = std::floor(p.y);
    float tx = p.x - fx, ty = p.y - fy;
    auto at = [&](int x, int y) {
      x = std::clamp(x, 0, n - 1);
      y = std::clamp(y, 0, n - 1);
      return page[size_t(y) * size_t(n) + size_t(x)];
    };
    int x = int(fx), y = int(fy);
    return glm::mix(glm::mix(at(x, y), at(x + 1, y), tx), glm::mix(at(x, y + 1), at(x + 1, y + 1), tx), ty);
  }

  const Scene& scene_;
  const AtlasLayout& atlas_;
  const BakePoints& points_;
  const RadianceField& field_;
  bool emitters_;
  const MetalEnvironments* metals_;
  bool final_;
};

}  // namespace

namespace {

// The sky as SurfaceRadiance carries it: uniform, the scene's own equirect image, or a gradient
// sampled into one at the texel centres of the same convention (256 × 128, read nearest).
void skyAsData(const Sky& sky, SurfaceRadiance& out) {
  switch (sky.type) {
    case SkyType::None: out.sky = glm::vec3(0.0f); return;
    case SkyType::Constant: out.sky = sky.radiance; return;
    case SkyType::Image:
      out.skyWidth = sky.imageWidth;
      out.skyHeight = sky.imageHeight;
      out.skyRgb = sky.imageRgb;
      out.skyScale = sky.scale;
      return;
    case SkyType::Gradient: break;
  }
  constexpr int w = 256, h = 128;
  const float pi = 3.14159265358979f;
  out.skyWidth = w;
  out.skyHeight = h;
  out.skyScale = 1.0f;
  out.skyRgb.resize(size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float theta = (float(y) + 0.5f) / float(h) * pi, phi = ((float(x) + 0.5f) / float(w) - 0.5f) * 2.0f * pi;
      const glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      const glm::vec3 L = skyRadiance(sky, d);
      for (int c = 0; c < 3; ++c) out.skyRgb[(size_t(y) * w + size_t(x)) * 3 + size_t(c)] = L[c];
    }
}

// What HitShader returns at a hit, as data for a backend that renders the scene
// (RadianceCapture::rendersSurfaces): the field's dilated pages read bilinearly, vertex-lit meshes'
// per-vertex radiance, and with `emitters` the sky and the shape lights. A metal sends its field
// value (its diffuse part): the rendering has no per-direction reflection (docs/bake.md "GL raster
// capture"). `black`: every surface sends nothing (a sky-only pass).
SurfaceRadiance surfaceRadianceOf(const Scene& scene, const AtlasLayout& atlas, const BakePoints& pts,
                                  const RadianceField& field, bool emitters, bool black) {
  SurfaceRadiance d;
  if (emitters) {
    skyAsData(scene.sky, d);
    d.shapeLightsFromScene(scene);
  } else {
    d.shapeLightRadiance.assign(scene.shapeLights.size(), glm::vec3(0.0f));
  }
  if (black) return d;
  d.bilinear = true;
  for (const auto& page : field.pages) {
    SurfaceRadiancePage p;
    p.width = p.height = field.pageSize;
    p.rgb.resize(page.size() * 3);
    for (size_t i = 0; i < page.size(); ++i)
      for (int c = 0; c < 3; ++c) p.rgb[i * 3 + size_t(c)] = page[i][c];
    d.pages.push_back(std::move(p));
  }
  d.instances.resize(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    SurfaceRadiance::Instance& di = d.instances[i];
    const int entry = i < atlas.entryOfInstance.size() ? atlas.entryOfInstance[i] : -1;
    if (entry >= 0) {
      const AtlasEntry& e = atlas.entries[size_t(entry)];
      di.page = e.page;
      di.uvScale = e.scale;
      di.uvOffset = e.offset;
      continue;
    }
    if (inst.mesh < 0 || i >= pts.vertexBase.size() || pts.vertexBase[i].empty()) continue;
    const auto& prims = scene.meshes[size_t(inst.mesh)].primitives;
    di.vertexRadiance.resize(prims.size());
    for (size_t pr = 0; pr < prims.size() && pr < pts.vertexBase[i].size(); ++pr) {
      const long base = pts.vertexBase[i][pr];
      if (base < 0) continue;
      di.vertexRadiance[pr].assign(field.perPoint.begin() + base,
                                   field.perPoint.begin() + base + long(prims[pr].positions.size()));
    }
  }
  return d;
}

}  // namespace

struct FinalLighting {
  BakePoints points;
  RadianceField field;
  std::shared_ptr<const MetalEnvironments> metals;  // null without metals
};

namespace {

// sampleLights' directions and irradiance without its shadow rays: the metals' captures test
// visibility themselves (through their own back faces, as their rays do).
class Unoccluded final : public RadianceCapture {
 public:
  CaptureResult capture(const std::vector<CapturePoint>&, const RadianceFn&, const CaptureOptions&) const override { return {}; }
  std::vector<uint8_t> occluded(const std::vector<ShadowRay>& rays, int) const override {
    return std::vector<uint8_t>(rays.size(), 0);
  }
};

// The sun and point/spot lights seen from every metal capture, as delta lights: the capture's
// rays never see them (they are analytic), so each is added to its environment where a ray
// from the capture towards it reaches it.
struct MetalLights {
  std::vector<std::vector<envmap::DeltaLight>> near, far;  // point/spot; the sun
};
MetalLights analyticLightsAt(const Scene& scene, const RadianceCapture& backend, const MetalEnvironments& metals,
                             bool sun, bool local, int threads) {
  const std::vector<glm::vec3> centres = metals.probeCentres();
  std::vector<CapturePoint> at;
  for (const glm::vec3& c : centres) at.push_back({c, glm::vec3(0.0f, 1.0f, 0.0f), true});
  const auto samples = sampleLights(scene, Unoccluded{}, at, sun, local, 0.0f, threads);
  std::vector<TraceRay> rays;
  std::vector<float> distance;  // to the light (point/spot), ∞ for the sun
  for (size_t k = 0; k < samples.size(); ++k)
    for (const LightSample& l : samples[k]) {
      rays.push_back({centres[k], l.direction, metals.instanceOfProbe(k)});
      float d = std::numeric_limits<float>::infinity();
      for (const PunctualLight& p : scene.lights)
        if (p.type != PunctualType::Directional && glm::length(glm::normalize(p.position - centres[k]) - l.direction) < 1e-5f)
          d = std::min(d, glm::length(p.position - centres[k]));
      distance.push_back(d);
    }
  // x: how far the ray went before geometry stopped it (∞: nothing did; shape lights never block).
  const std::vector<glm::vec3> reach = backend.radianceAlong(
      rays,
      [](const SurfaceHit& hit, const glm::vec3&) {
        return glm::vec3(hit.kind == SurfaceHit::Kind::Mesh ? hit.distance : std::numeric_limits<float>::infinity());
      },
      threads);
  MetalLights out;
  out.near.resize(samples.size());
  out.far.resize(samples.size());
  size_t r = 0;
  for (size_t k = 0; k < samples.size(); ++k)
    for (const LightSample& l : samples[k]) {
      if (r < reach.size() && reach[r].x >= distance[r])
        (std::isinf(distance[r]) ? out.far : out.near)[k].push_back({l.direction, l.irradiance});
      ++r;
    }
  return out;
}

bool hasEmissiveStaticGeometry(const Scene& scene) {
  for (const Instance& inst : scene.instances) {
    if (inst.dynamic || inst.mesh < 0) continue;
    for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
      if (p.material >= 0 && glm::any(glm::greaterThan(scene.materials[size_t(p.material)].emissive, glm::vec3(0.0f))))
        return true;
  }
  return false;
}

}  // namespace

float defaultNormalOffset(const Scene& scene) {
  Bounds b;
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0) continue;
    for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
      for (const glm::vec3& v : p.positions) b.extend(glm::vec3(inst.transform * glm::vec4(v, 1.0f)));
  }
  float diag = b.empty ? 1.0f : glm::length(b.max - b.min);
  return std::max(1e-4f, 1e-5f * diag);
}

LightmapLighting bakeLightmap(const Scene& scene, const AtlasLayout& atlas, const TexelSet& texels,
                              const RadianceCapture& capture, const RadiosityOptions& options) {
  LightmapLighting out;
  out.pageSize = atlas.pageSize;
  const size_t pageTexels = size_t(atlas.pageSize) * size_t(atlas.pageSize);
  out.sh.resize(size_t(atlas.pageCount));
  for (auto& page : out.sh) assignPageBuffer(page, pageTexels, math::Sh1Rgb{});
  out.valid.assign(size_t(atlas.pageCount), std::vector<uint8_t>(pageTexels, 0));
  out.captured.assign(size_t(atlas.pageCount), std::vector<uint8_t>(pageTexels, 0));

  const float offset = options.normalOffset > 0.0f ? options.normalOffset : defaultNormalOffset(scene);
  // Metals (the plan's Effect::Metals): one prefiltered environment per metallic instance per pass.
  std::shared_ptr<MetalEnvironments> metals;
  if (options.metals) {
    MetalEnvironmentOptions mo;
    mo.threads = options.threads;
    mo.normalOffset = offset;
    mo.size = uint32_t(std::clamp(options.metalEnvironmentSize, 4, 256));
    mo.captureSize = 2 * int(mo.size);
    mo.probeSpacing = options.metalProbeSpacing;
    metals = std::make_shared<MetalEnvironments>(scene, mo);
    if (metals->empty()) metals.reset();
  }
  BakePoints pts = gatherPoints(scene, atlas, texels, options.threads, metals.get());

  if (pts.texelCount == 0) {
    out.notes.push_back("lightmap: skipped, no lightmapped texels");
    return out;
  }
  CaptureOptions co;
  co.cubeResolution = options.cubeResolution;
  co.jitter = options.jitter;
  co.sampler = options.sampler;
  co.cubeFrame = options.cubeFrame;
  co.hemisphereSamples = options.hemisphereSamples;
  co.seed = options.seed;
  co.threads = options.threads;
  co.normalOffset = offset;
  co.adaptiveRays = options.adaptiveRays;
  co.adaptiveTolerance = options.adaptiveTolerance;

  // The plan (cooker/plan) may leave the emitters or the analytic lights out.
  bool hasLocal = false, hasSun = options.directLight && scene.sun() != nullptr;
  for (const PunctualLight& l : scene.lights) hasLocal |= options.directLight && l.type != PunctualType::Directional;
  const bool emissiveGeometry = options.emissivePass && hasEmissiveStaticGeometry(scene);
  const bool emissive = options.emissivePass && (scene.sky.type != SkyType::None || !scene.shapeLights.empty() ||
                                                 emissiveGeometry || options.forceEmissivePass);
  const bool emitters = emissive || hasLocal;

  std::vector<std::vector<LightSample>> sunSamples, localSamples;
  if (hasSun) sunSamples = sampleLights(scene, capture, pts.points, true, false, offset, options.threads);
  if (hasLocal) localSamples = sampleLights(scene, capture, pts.points, false, true, offset, options.threads);
  for (const auto& v : sunSamples) out.lightSamples += v.size();
  for (const auto& v : localSamples) out.lightSamples += v.size();

  std::vector<math::Sh1Rgb> accumulated;
  assignPageBuffer(accumulated, pts.points.size(), math::Sh1Rgb{});
  std::vector<glm::vec3> prevE(pts.points.size(), glm::vec3(0.0f));
  double accumulatedEnergy = 0.0;

  // Convergence of the bounces: per (instance, channel) irradiance sums of every pass, and the
  // last passes' SH for the tail (bounceExtrapolation only).
  const bool extrapolate = options.bounceExtrapolation && options.bouncesOn;
  const size_t groups = scene.instances.size();
  std::vector<std::vector<glm::dvec3>> groupIncrements;  // [bounce pass][instance]
  std::vector<glm::dvec3> groupTotals(groups, glm::dvec3(0.0));
  std::deque<std::vector<math::Sh1Rgb>> recentSh;        // the last kTailPasses bounce passes
  constexpr size_t kTailPasses = 3;

  // The analytic lights seen from every metal capture (RadiosityOptions::metals).
  auto metalLights = [&]() { return analyticLightsAt(scene, capture, *metals, hasSun, hasLocal, options.threads); };

  // share: of the first pass's rays (laterPassRays); 1 = as configured.
  auto runPass = [&](int pass, const std::vector<glm::vec3>& lo, bool seesEmitters, double share) {
    auto start = std::chrono::steady_clock::now();
    if (options.passStarts) options.passStarts(pass, lo, seesEmitters);
    CaptureOptions passOptions = co;
    if (share < 1.0) {
      if (co.sampler == CaptureSampler::Hemisphere) {
        const int firstRows = co.hemisphereSamples > 0
                                  ? std::max(1, int(std::lround(std::sqrt(double(co.hemisphereSamples) / 3.0))))
                                  : std::max(1, co.cubeResolution);
        const int rows = laterPassResolution(firstRows, share);
        passOptions.hemisphereSamples = 3 * rows * rows;
      } else {
        passOptions.cubeResolution = laterPassResolution(co.cubeResolution, share);
      }
    }
    passOptions.seed = options.seed + uint32_t(pass) * 7919u;  // new strata per pass
    if (options.progress) passOptions.progress = [&](size_t done, size_t all) { options.progress(pass, done, all); };
    // Pass 1 without emissive geometry or shape lights: every hit is black, the sky is all there
    // is, and no hit is shaded (so the pass needs no radiance field).
    passOptions.occlusionOnly = pass == 1 && !emissiveGeometry && scene.shapeLights.empty();
    const RadianceField field = passOptions.occlusionOnly
                                    ? RadianceField{}
                                    : makeField(pts, lo, atlas.pageCount, atlas.pageSize, options.dilationPasses, options.threads);
    HitShader shader(scene, atlas, pts, field, seesEmitters, pass >= 2 ? metals.get() : nullptr);
    // A backend that renders reads the same light as data (its failure is its own to report).
    if (capture.rendersSurfaces())
      (void)capture.setSurfaceRadiance(surfaceRadianceOf(scene, atlas, pts, field, seesEmitters, passOptions.occlusionOnly));
    AdaptiveResult r;
    if (pass == 1 && !emissive) {
      // Only the point/spot lights' analytic term: nothing to capture.
      r.sh.assign(pts.points.size(), math::Sh1Rgb{});
      r.capturedPoint.assign(pts.points.size(), 0);
    } else {
      InterpolationSettings is;
      is.passes = options.interpolationPasses;
      is.threshold = options.interpolationThreshold;
      is.oneSided = options.oneSidedInterpolation;
      is.linearTest = options.linearInterpolationTest;
      r = captureAdaptive(capture, pts, texels, shader, passOptions, is);
    }
    if (pass == 1 && hasLocal)
      for (size_t i = 0; i < pts.points.size(); ++i) r.sh[i] += shFrom(localSamples[i]);
    if (metals && (!(pass == 1 && !emissive) || (pass == 1 && (hasSun || hasLocal)))) {
      // What this pass's captures saw, seen from every metal: the next pass reflects it. Pass 1's
      // also holds the analytic lights (the sun, the point/spot lights), which no ray sees: their
      // light reaches the points in pass 1 (local) or in pass 2's source (the sun's bounce), so
      // pass 2 is where the metals reflect them too.
      const bool occlusionOnly = passOptions.occlusionOnly;
      const RadianceFn seen = [&shader, occlusionOnly](const SurfaceHit& hit, const glm::vec3& d) {
        return occlusionOnly && hit.kind != SurfaceHit::Kind::Miss ? glm::vec3(0.0f) : shader(hit, d);
      };
      const MetalLights lights = pass == 1 ? metalLights() : MetalLights{};
      r.rays += metals->capture(capture, seen, lights.near, lights.far);
    }
    PassReport rep;
    rep.pass = pass;
    rep.rays = r.rays;
    rep.captured = r.captured;
    rep.interpolated = r.interpolated;
    rep.refinedAtEdges = r.refinedAtEdges;
    rep.refinedByValue = r.refinedByValue;
    rep.earlyStops = r.earlyStops;
    std::vector<std::vector<glm::vec3>> passE(options.keepPassIrradiance ? size_t(atlas.pageCount) : 0);
    for (auto& page : passE) assignPageBuffer(page, pageTexels, glm::vec3(0.0f));
    for (size_t i = 0; i < pts.points.size(); ++i) {
      accumulated[i] += r.sh[i];
      prevE[i] = glm::max(math::shIrradiance(r.sh[i], pts.normals[i]), glm::vec3(0.0f));
      if (i < pts.texelCount) {
        if (options.keepPassIrradiance) passE[size_t(pts.texelOf[i].first)][pts.texelOf[i].second] = prevE[i];
        rep.energy += math::luma(prevE[i]);
      }
    }
    accumulatedEnergy += rep.energy;
    if (extrapolate) {
      std::vector<glm::dvec3> sums(groups, glm::dvec3(0.0));
      for (size_t i = 0; i < pts.points.size(); ++i) sums[size_t(pts.instanceOf[i])] += glm::dvec3(prevE[i]);
      for (size_t g = 0; g < groups; ++g) groupTotals[g] += sums[g];
      if (pass >= 2) {
        groupIncrements.push_back(std::move(sums));
        recentSh.push_back(r.sh);
        if (recentSh.size() > kTailPasses) recentSh.pop_front();
      }
    }
    rep.relativeGain = accumulatedEnergy > 0.0 ? rep.energy / accumulatedEnergy : 0.0;
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.rays += rep.rays;
    out.passes.push_back(rep);
    out.passIrradiance.push_back(std::move(passE));
    if (out.passes.size() == 1)
      for (size_t i = 0; i < pts.texelCount; ++i) out.captured[size_t(pts.texelOf[i].first)][pts.texelOf[i].second] = r.capturedPoint[i];
  };

  // Pass 1: emitters.
  std::vector<glm::vec3> lo(pts.points.size());
  if (emitters) {
    for (size_t i = 0; i < pts.points.size(); ++i) lo[i] = pts.materials[i].emission;
    runPass(1, lo, true, 1.0);
  } else {
    out.notes.push_back(options.emissivePass
                            ? "pass 1: skipped, the scene has no sky, emissive surface, shape light or point/spot light"
                            : "pass 1: skipped, the plan leaves the emitters out");
    // The sun alone: the metals' first environment is the sun's, which pass 2 reflects.
    if (metals && hasSun) {
      const MetalLights lights = metalLights();
      out.rays += metals->capture(capture, [](const SurfaceHit&, const glm::vec3&) { return glm::vec3(0.0f); },
                                  lights.near, lights.far);
    }
  }

  // The tail of every (instance, channel) series from the bounce passes so far.
  struct GroupTail {
    glm::dvec3 ratio{0.0};
    glm::dvec3 factor{0.0};  // tail = factor × (the mean of the last passes' increments, r-weighted)
  };
  auto estimateTails = [&](std::vector<GroupTail>& tails) {
    BounceTail sum;
    tails.assign(groups, GroupTail{});
    const size_t n = groupIncrements.size();
    glm::dvec3 total(0.0), tail(0.0), bound(0.0), remaining(0.0);
    // How far each instance's points are from decaying by its ratio: Σ |E_n − r·E_n−1| per
    // channel, with the ratios estimated below (a part of the instance that decays at another
    // rate, or noise, shows here; the tail multiplies it).
    std::vector<glm::dvec3> deviation(groups, glm::dvec3(0.0));
    // Per channel, over the instances: a series whose ratio still rises toward the others' (or
    // wanders in their noise) gets a tail under the settled ones' ceiling (estimateSceneTails).
    std::vector<std::array<TailEstimate, 3>> estimates(groups);
    for (int c = 0; c < 3; ++c) {
      std::vector<std::vector<double>> series(groups, std::vector<double>(n));
      for (size_t g = 0; g < groups; ++g)
        for (size_t k = 0; k < n; ++k) series[g][k] = groupIncrements[k][g][c];
      std::vector<TailEstimate> channel(groups);
      if (options.tailCeiling)
        channel = estimateSceneTails(series);
      else
        for (size_t g = 0; g < groups; ++g) channel[g] = estimateTail(series[g]);
      for (size_t g = 0; g < groups; ++g) estimates[g][size_t(c)] = channel[g];
    }
    if (recentSh.size() >= 2) {
      const auto& shN = recentSh[recentSh.size() - 1];
      const auto& shP = recentSh[recentSh.size() - 2];
      for (size_t i = 0; i < pts.points.size(); ++i) {
        const size_t g = size_t(pts.instanceOf[i]);
        const glm::dvec3 eN(glm::max(math::shIrradiance(shN[i], pts.normals[i]), glm::vec3(0.0f)));
        const glm::dvec3 eP(glm::max(math::shIrradiance(shP[i], pts.normals[i]), glm::vec3(0.0f)));
        for (int c = 0; c < 3; ++c)
          if (estimates[g][size_t(c)].extrapolate) deviation[g][c] += std::abs(eN[c] - estimates[g][size_t(c)].ratio * eP[c]);
      }
    }
    for (size_t g = 0; g < groups; ++g) {
      total += groupTotals[g];
      for (int c = 0; c < 3; ++c) {
        std::vector<double> series(n);
        for (size_t k = 0; k < n; ++k) series[k] = groupIncrements[k][g][c];
        const double last = n ? series[n - 1] : 0.0;
        if (!(last > 0.0)) continue;
        ++sum.series;
        const TailEstimate t = estimates[g][size_t(c)];
        if (!t.extrapolate) {
          // No tail: what is left is at least what a geometric decay at the last ratio would
          // still add, and unknown (so the bake goes on) while the increments do not shrink.
          if (!*sum.firstRefusal) sum.firstRefusal = t.why;
          const double r = n >= 2 && series[n - 2] > 0.0 ? last / series[n - 2] : 1.0;
          remaining[c] += r < 1.0 ? last * r / (1.0 - r) : std::numeric_limits<double>::infinity();
          continue;
        }
        ++sum.extrapolated;
        sum.underCeiling += t.underCeiling ? 1 : 0;
        // The tail multiplies the r-weighted mean of the last kTailPasses increments (each
        // an estimate of the last one under a constant ratio, so the mean is less noisy).
        double mean = 0.0, weight = 1.0;
        const size_t m = std::min(kTailPasses, n);
        for (size_t j = 0; j < m; ++j, weight *= t.ratio) mean += weight * series[n - 1 - j];
        mean /= double(m);
        tails[g].ratio[c] = t.ratio;
        tails[g].factor[c] = t.tailFactor;
        const double b = t.boundFactor * std::max(mean, last) + t.tailFactor * std::abs(mean - last) +
                         t.tailFactor * deviation[g][c];
        tail[c] += t.tailFactor * mean;
        bound[c] += b;
        remaining[c] += b;
      }
    }
    auto luma = [](const glm::dvec3& v) { return double(math::luma(glm::vec3(v))); };
    sum.total = luma(total + tail);
    sum.tail = luma(tail);
    sum.bound = luma(bound);
    sum.remaining = luma(remaining);
    return sum;
  };
  std::vector<GroupTail> tails;

  // Pass 2: the analytic lights (with visibility) and pass 1, reflected.
  if (!hasSun && !emitters) {
    out.notes.push_back("pass 2+: skipped, no light in the scene: the lightmap is black");
  } else {
    int maxBounces = !options.bouncesOn ? 0 : options.bounces >= 0 ? options.bounces : options.maxPasses - 1;
    for (int bounce = 1; bounce <= maxBounces; ++bounce) {
      for (size_t i = 0; i < pts.points.size(); ++i) {
        glm::vec3 source = prevE[i];
        if (bounce == 1 && hasSun) source += irradianceFrom(sunSamples[i], pts.normals[i]);
        lo[i] = pts.materials[i].albedo * kInvPi * source;
      }
      // Passes that see only reflected light need fewer rays (laterPassRays); the sun's bounce
      // is a direct pass.
      double share = 1.0;
      if (!(bounce == 1 && hasSun)) {
        double direct = 0.0;
        for (const PassReport& p : out.passes)
          if (p.pass == 1 || (p.pass == 2 && hasSun)) direct = std::max(direct, p.energy);
        share = laterPassShare(options.laterPassRays, out.passes.empty() ? 0.0 : out.passes.back().energy, direct);
      }
      runPass(bounce + 1, lo, false, share);
      const PassReport& last = out.passes.back();
      if (extrapolate) {
        out.tail = estimateTails(tails);
        if (options.bounces < 0 && (last.energy <= 0.0 || out.tail.remaining < options.autoEpsilon * out.tail.total))
          break;
      } else if (options.bounces < 0 && bounce >= 1 && (last.energy <= 0.0 || last.relativeGain < options.autoEpsilon)) {
        break;
      }
    }
    const bool converged = extrapolate ? out.tail.remaining < options.autoEpsilon * out.tail.total
                                       : !out.passes.empty() && out.passes.back().relativeGain < options.autoEpsilon;
    if (options.bounces < 0 && options.bouncesOn && !out.passes.empty() && !converged && out.passes.back().energy > 0.0)
      out.notes.push_back("bounces auto: stopped at the " + std::to_string(options.maxPasses) + "-pass ceiling");
    if (extrapolate && !recentSh.empty()) {
      // Every point's tail: its instance's factor per channel × the r-weighted mean of its
      // last increments.
      for (size_t i = 0; i < pts.points.size(); ++i) {
        const GroupTail& t = tails[size_t(pts.instanceOf[i])];
        if (t.factor == glm::dvec3(0.0)) continue;
        for (int c = 0; c < 3; ++c) {
          if (!(t.factor[c] > 0.0)) continue;
          for (int k = 0; k < 4; ++k) {
            double mean = 0.0, weight = 1.0;
            for (size_t j = 0; j < recentSh.size(); ++j, weight *= t.ratio[c])
              mean += weight * double(recentSh[recentSh.size() - 1 - j][i].c[size_t(k)][c]);
            accumulated[i].c[size_t(k)][c] += float(t.factor[c] * mean / double(recentSh.size()));
          }
        }
      }
      char line[256];
      std::snprintf(line, sizeof line,
                    "bounce tail: %zu of %zu instance channels extrapolated%s, %.2f %% of the total, error bound %.3f %%",
                    out.tail.extrapolated, out.tail.series,
                    out.tail.underCeiling ? (" (" + std::to_string(out.tail.underCeiling) + " under the settled ones' ratio)").c_str() : "",
                    out.tail.total > 0.0 ? 100.0 * out.tail.tail / out.tail.total : 0.0,
                    out.tail.total > 0.0 ? 100.0 * out.tail.bound / out.tail.total : 0.0);
      out.notes.push_back(std::string(line) + (out.tail.extrapolated < out.tail.series
                                                   ? std::string("; the others are the plain series (") +
                                                         out.tail.firstRefusal + ")"
                                                   : std::string()));
    }
  }

  {
    // Final outgoing radiance of every bake point, for captures after the bake.
    std::vector<glm::vec3> finalLo(pts.points.size());
    for (size_t i = 0; i < pts.points.size(); ++i) {
      glm::vec3 e = glm::max(math::shIrradiance(accumulated[i], pts.normals[i]), glm::vec3(0.0f));
      if (hasSun) e += irradianceFrom(sunSamples[i], pts.normals[i]);
      // A metal's final field is its diffuse part only: the hit adds its emission (HitShader).
      const bool metal = !pts.metal.empty() && pts.metal[i];
      finalLo[i] = (metal ? glm::vec3(0.0f) : pts.materials[i].emission) + pts.materials[i].albedo * kInvPi * e;
    }
    if (metals)
      out.notes.push_back(metals->supported()
                              ? "metals: " + std::to_string(metals->instanceCount()) + " metallic instance(s) reflect " +
                                    std::to_string(metals->probeCount()) + " prefiltered environment capture(s) each pass"
                              : "metals: the capture backend traces no single rays; metals reflect nothing");
    for (size_t i = 0; i < pts.texelCount; ++i) {
      out.sh[size_t(pts.texelOf[i].first)][pts.texelOf[i].second] = accumulated[i];
      out.valid[size_t(pts.texelOf[i].first)][pts.texelOf[i].second] = 1;
    }
    auto fin = std::make_shared<FinalLighting>();
    fin->field = makeField(pts, finalLo, atlas.pageCount, atlas.pageSize, options.dilationPasses, options.threads);
    fin->points = std::move(pts);  // the bake is done with them
    fin->metals = metals;
    out.final = std::move(fin);
  }
  for (size_t pg = 0; pg < out.sh.size(); ++pg) dilate(out.sh[pg], out.valid[pg], atlas.pageSize, options.dilationPasses, options.threads);
  return out;
}

RadianceFn finalRadiance(const Scene& scene, const AtlasLayout& atlas, const LightmapLighting& lighting) {
  std::shared_ptr<const FinalLighting> fin = lighting.final;
  if (!fin) {
    // Nothing was baked: only the sky and the emitters shine.
    return [&scene](const SurfaceHit& hit, const glm::vec3& dir) {
      if (hit.kind == SurfaceHit::Kind::Miss) return skyRadiance(scene.sky, dir);
      if (hit.kind == SurfaceHit::Kind::ShapeLight) return scene.shapeLights[size_t(hit.shapeLight)].radiance;
      return glm::vec3(0.0f);
    };
  }
  return [&scene, &atlas, fin](const SurfaceHit& hit, const glm::vec3& dir) {
    return HitShader(scene, atlas, fin->points, fin->field, true, fin->metals.get(), true)(hit, dir);
  };
}

std::vector<std::vector<glm::vec3>> accumulatedIrradiance(const LightmapLighting& lighting, const TexelSet& texels) {
  std::vector<std::vector<glm::vec3>> out(lighting.sh.size());
  for (size_t pg = 0; pg < lighting.sh.size(); ++pg) {
    out[pg].assign(lighting.sh[pg].size(), glm::vec3(0.0f));
    for (size_t i = 0; i < lighting.sh[pg].size(); ++i) {
      if (!lighting.valid[pg][i]) continue;
      glm::vec3 n = texels.pages[pg].texels[i].normal;
      if (n == glm::vec3(0.0f)) n = glm::vec3(0.0f, 1.0f, 0.0f);  // dilated padding: no surface of its own
      out[pg][i] = glm::max(math::shIrradiance(lighting.sh[pg][i], n), glm::vec3(0.0f));
    }
  }
  return out;
}

}  // namespace glim::cook
