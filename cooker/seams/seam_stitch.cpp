#include "cooker/seams/seam_stitch.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "cooker/seams/seam_discontinuity.h"
#include "runtime/math/lightmap_codec.h"

namespace glim::cook {

using SparseMatrix = Eigen::SparseMatrix<double>;

// D: one row per usable pair, one column per texel free to move; +weight for side A's taps,
// −weight for side B's. (DᵀD + λI) factorised.
struct PageSeamSystem {
  std::vector<uint32_t> texels;            // the variables, sorted
  std::vector<const SeamSample*> usable;   // the pairs, in sample order
  SparseMatrix d;
  Eigen::SimplicialLDLT<SparseMatrix> solver;
};

namespace {

bool readsLitTexels(const SeamSample& s, const std::vector<uint8_t>& hasLighting) {
  for (const TexelFootprint& f : s.side)
    for (int k = 0; k < f.count; ++k)
      if (!hasLighting[f.texel[size_t(k)]]) return false;
  return true;
}

size_t variableOf(const PageSeamSystem& sys, uint32_t texel) {
  return size_t(std::lower_bound(sys.texels.begin(), sys.texels.end(), texel) - sys.texels.begin());
}

// Null when the page has no usable pair (or the factorisation failed: nothing moves there).
std::shared_ptr<PageSeamSystem> buildPage(const std::vector<const SeamSample*>& samples,
                                          const std::vector<uint8_t>& hasLighting, double lambda, size_t& skipped) {
  auto sys = std::make_shared<PageSeamSystem>();
  for (const SeamSample* s : samples) {
    if (readsLitTexels(*s, hasLighting)) sys->usable.push_back(s);
    else ++skipped;
  }
  for (const SeamSample* s : sys->usable)
    for (const TexelFootprint& f : s->side)
      for (int k = 0; k < f.count; ++k) sys->texels.push_back(f.texel[size_t(k)]);
  std::sort(sys->texels.begin(), sys->texels.end());
  sys->texels.erase(std::unique(sys->texels.begin(), sys->texels.end()), sys->texels.end());

  std::vector<Eigen::Triplet<double>> triplets;
  for (size_t r = 0; r < sys->usable.size(); ++r) {
    std::pair<int, double> row[8];
    int n = 0;
    for (int side = 0; side < 2; ++side) {
      const TexelFootprint& f = sys->usable[r]->side[side];
      for (int k = 0; k < f.count; ++k) {
        const int v = int(variableOf(*sys, f.texel[size_t(k)]));
        const double w = side == 0 ? double(f.weight[size_t(k)]) : -double(f.weight[size_t(k)]);
        int j = 0;
        while (j < n && row[j].first != v) ++j;  // a texel both sides read (where a cut ends)
        if (j < n) row[j].second += w;
        else row[n++] = {v, w};
      }
    }
    for (int j = 0; j < n; ++j) triplets.emplace_back(int(r), row[j].first, row[j].second);
  }
  if (sys->usable.empty()) return nullptr;
  const int vars = int(sys->texels.size());
  sys->d.resize(int(sys->usable.size()), vars);
  sys->d.setFromTriplets(triplets.begin(), triplets.end());
  SparseMatrix m = sys->d.transpose() * sys->d;
  SparseMatrix identity(vars, vars);
  identity.setIdentity();
  m += lambda * identity;
  sys->solver.compute(m);
  if (sys->solver.info() != Eigen::Success) return nullptr;
  return sys;
}

// x minimising |D x|² + λ |x − x0|²: x0 + δ with (DᵀD + λI) δ = −Dᵀ D x0.
Eigen::VectorXd solveChannel(const PageSeamSystem& sys, const Eigen::VectorXd& x0) {
  const Eigen::VectorXd rhs = -(sys.d.transpose() * (sys.d * x0));
  Eigen::VectorXd delta = sys.solver.solve(rhs);
  for (Eigen::Index i = 0; i < delta.size(); ++i)
    if (!std::isfinite(delta[i])) delta[i] = 0.0;
  return x0 + delta;
}

double maxGap(const PageSeamSystem& sys, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = sys.d * x;
  return r.size() ? r.cwiseAbs().maxCoeff() : 0.0;
}

// ±1 code moves, texel by texel in order, while one lowers |D c|² + λ |c − c0|².
size_t polishChannel(const PageSeamSystem& sys, Eigen::VectorXd& c, const Eigen::VectorXd& c0, double lambda, int sweeps) {
  Eigen::VectorXd r = sys.d * c;
  size_t moves = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool changed = false;
    for (Eigen::Index j = 0; j < c.size(); ++j) {
      double g = 0.0, h = 0.0;
      for (SparseMatrix::InnerIterator it(sys.d, j); it; ++it) {
        g += it.value() * r[it.row()];
        h += it.value() * it.value();
      }
      const double off = c[j] - c0[j];
      double best = -1e-9;
      int step = 0;
      for (int delta : {1, -1}) {
        if (c[j] + delta < 0.0 || c[j] + delta > 255.0) continue;
        const double gain = 2.0 * delta * g + h + lambda * (2.0 * delta * off + 1.0);
        if (gain < best) {
          best = gain;
          step = delta;
        }
      }
      if (step == 0) continue;
      c[j] += step;
      for (SparseMatrix::InnerIterator it(sys.d, j); it; ++it) r[it.row()] += step * it.value();
      ++moves;
      changed = true;
    }
    if (!changed) break;
  }
  return moves;
}

// One side of a pair as the runtime's texture2D returns it: both pages' filtered bytes in [0, 1].
struct FilteredSide {
  glm::vec4 a{0.0f}, b{0.0f};
};

// |(E_A − E_B) / range|² at the pair's normal + tiltWeight × the same at the tilted normals;
// `gap` receives the largest channel's gap at the pair's normal.
double pairCost(const FilteredSide& x, const FilteredSide& y, const SeamPairNormals& normals, float maxLuma,
                const glm::vec3& inverseRange, double tiltWeight, double& gap) {
  const math::DecodedLightmapTexel dx = math::decodeFilteredLightmapTexel(x.a, x.b, maxLuma);
  const math::DecodedLightmapTexel dy = math::decodeFilteredLightmapTexel(y.a, y.b, maxLuma);
  double cost = 0.0;
  for (int k = 0; k < (tiltWeight > 0.0 ? 5 : 1); ++k) {
    const glm::vec3 g = (math::lightmapIrradiance(dx, normals.n[k]) - math::lightmapIrradiance(dy, normals.n[k])) * inverseRange;
    cost += (k == 0 ? 1.0 : tiltWeight) * double(glm::dot(g, g));
    if (k == 0) gap = double(std::max({std::fabs(g.x), std::fabs(g.y), std::fabs(g.z)}));
  }
  return cost;
}

// A code move costs this in the decoded objective (gaps / range, squared): moves stop where
// they would gain less than a gap of 3e-5 of the range.
constexpr double kDecodedMoveCost = 1e-9;
// Only the texels of pairs whose gap is above this move (chosen afresh every sweep).
constexpr double kDecodedPolishFrom = 0.5 / 255.0;

// ±1 moves of any of a texel's 7 channels, texel by texel in order, while one lowers the
// sum of the pairs' costs (pairCost) + kDecodedMoveCost per code² away from `codes0`.
size_t polishDecoded(const PageSeamSystem& sys, std::vector<std::array<double, 7>>& codes,
                     const std::vector<std::array<double, 7>>& codes0, float maxLuma, const glm::vec3& range,
                     const SeamStitchOptions& options) {
  const size_t pairs = sys.usable.size();
  glm::vec3 inverseRange(0.0f);
  for (int c = 0; c < 3; ++c) inverseRange[c] = range[c] > 0.0f ? 1.0f / range[c] : 0.0f;
  struct Use {  // a pair reading a texel, with the texel's weight on each side
    uint32_t pair;
    float weight[2];
  };
  std::vector<std::vector<Use>> uses(sys.texels.size());
  std::vector<std::vector<uint32_t>> readBy(pairs);  // per pair, its texels' variables
  std::vector<std::array<FilteredSide, 2>> sides(pairs);
  std::vector<SeamPairNormals> normals(pairs);
  for (size_t p = 0; p < pairs; ++p) {
    normals[p] = seamPairNormals(sys.usable[p]->normal);
    for (int side = 0; side < 2; ++side) {
      const TexelFootprint& f = sys.usable[p]->side[side];
      FilteredSide& fs = sides[p][size_t(side)];
      for (int k = 0; k < f.count; ++k) {
        const size_t v = variableOf(sys, f.texel[size_t(k)]);
        const float w = f.weight[size_t(k)];
        std::vector<Use>& u = uses[v];
        if (u.empty() || u.back().pair != uint32_t(p)) {
          u.push_back({uint32_t(p), {0.0f, 0.0f}});
          readBy[p].push_back(uint32_t(v));
        }
        u.back().weight[side] += w;
        for (int c = 0; c < 4; ++c) fs.a[c] += w * float(codes[v][size_t(c)] / 255.0);
        for (int c = 0; c < 3; ++c) fs.b[c] += w * float(codes[v][size_t(4 + c)] / 255.0);
        fs.b[3] += w;  // B.a is reserved: 255
      }
    }
  }
  std::vector<double> cost(pairs), gap(pairs);
  for (size_t p = 0; p < pairs; ++p)
    cost[p] = pairCost(sides[p][0], sides[p][1], normals[p], maxLuma, inverseRange, options.tiltWeight, gap[p]);
  auto moved = [](FilteredSide s, int channel, float step) {
    if (channel < 4) s.a[channel] += step;
    else s.b[channel - 4] += step;
    return s;
  };
  size_t moves = 0;
  std::vector<uint8_t> active(sys.texels.size());
  for (int sweep = 0; sweep < options.decodedSweeps; ++sweep) {
    std::fill(active.begin(), active.end(), 0);
    for (size_t p = 0; p < pairs; ++p)
      if (gap[p] > kDecodedPolishFrom)
        for (uint32_t v : readBy[p]) active[v] = 1;
    bool changed = false;
    for (size_t v = 0; v < sys.texels.size(); ++v) {
      if (!active[v]) continue;
      double best = -kDecodedMoveCost, unused = 0.0;
      int bestChannel = -1, bestStep = 0;
      for (int c = 0; c < 7; ++c)
        for (int step : {1, -1}) {
          const double next = codes[v][size_t(c)] + step;
          if (next < 0.0 || next > 255.0) continue;
          double gain = kDecodedMoveCost * (2.0 * step * (codes[v][size_t(c)] - codes0[v][size_t(c)]) + 1.0);
          for (const Use& u : uses[v]) {
            const auto& sd = sides[u.pair];
            gain += pairCost(moved(sd[0], c, u.weight[0] * float(step) / 255.0f),
                             moved(sd[1], c, u.weight[1] * float(step) / 255.0f), normals[u.pair], maxLuma,
                             inverseRange, options.tiltWeight, unused) -
                    cost[u.pair];
          }
          if (gain < best) {
            best = gain;
            bestChannel = c;
            bestStep = step;
          }
        }
      if (bestChannel < 0) continue;
      codes[v][size_t(bestChannel)] += bestStep;
      for (const Use& u : uses[v]) {
        auto& sd = sides[u.pair];
        for (int side = 0; side < 2; ++side)
          sd[size_t(side)] = moved(sd[size_t(side)], bestChannel, u.weight[side] * float(bestStep) / 255.0f);
        cost[u.pair] = pairCost(sd[0], sd[1], normals[u.pair], maxLuma, inverseRange, options.tiltWeight, gap[u.pair]);
      }
      ++moves;
      changed = true;
    }
    if (!changed) break;
  }
  return moves;
}

}  // namespace

SeamSystems buildSeamSystems(const SeamSamples& seams, const std::vector<std::vector<uint8_t>>& hasLighting,
                             const SeamStitchOptions& options) {
  SeamSystems out;
  out.lambda = options.lambda;
  out.pages.resize(hasLighting.size());
  std::vector<std::vector<const SeamSample*>> byPage(hasLighting.size());
  for (const SeamSample& s : seams.samples)
    if (s.page >= 0 && size_t(s.page) < byPage.size()) byPage[size_t(s.page)].push_back(&s);
  for (size_t pg = 0; pg < byPage.size(); ++pg) {
    if (byPage[pg].empty()) continue;
    out.pages[pg] = buildPage(byPage[pg], hasLighting[pg], options.lambda, out.skippedPairs);
    if (!out.pages[pg]) continue;
    out.pairs += out.pages[pg]->usable.size();
    out.texels += out.pages[pg]->texels.size();
  }
  return out;
}

void stitchLightmapSeams(LightmapLighting& lighting, const SeamSystems& systems, StitchedTexels* original) {
  if (original) original->assign(lighting.sh.size(), {});
  for (size_t pg = 0; pg < lighting.sh.size() && pg < systems.pages.size(); ++pg) {
    if (!systems.pages[pg]) continue;
    const PageSeamSystem& sys = *systems.pages[pg];
    std::vector<math::Sh1Rgb>& sh = lighting.sh[pg];
    if (original)
      for (uint32_t t : sys.texels) (*original)[pg].emplace_back(t, sh[t]);
    const Eigen::Index n = Eigen::Index(sys.texels.size());
    for (int k = 0; k < 4; ++k)
      for (int ch = 0; ch < 3; ++ch) {
        Eigen::VectorXd x0(n);
        for (Eigen::Index i = 0; i < n; ++i) x0[i] = double(sh[sys.texels[size_t(i)]].c[size_t(k)][ch]);
        const Eigen::VectorXd x = solveChannel(sys, x0);
        for (Eigen::Index i = 0; i < n; ++i) sh[sys.texels[size_t(i)]].c[size_t(k)][ch] = float(x[i]);
      }
  }
}

EncodedStitchStats stitchEncodedSeams(EncodedLightmap& encoded, const SeamSystems& systems,
                                      const glm::vec3& irradianceRange, const SeamStitchOptions& options) {
  EncodedStitchStats stats;
  for (size_t pg = 0; pg < encoded.pages.size() && pg < systems.pages.size(); ++pg) {
    if (!systems.pages[pg]) continue;
    const PageSeamSystem& sys = *systems.pages[pg];
    EncodedLightmapPage& page = encoded.pages[pg];
    const Eigen::Index n = Eigen::Index(sys.texels.size());
    // Channels: page A's four, then page B's chroma and distance field (B.a is reserved).
    auto byte = [&](int channel, Eigen::Index i) -> uint8_t& {
      std::vector<uint8_t>& image = channel < 4 ? page.image0 : page.image1;
      return image[size_t(sys.texels[size_t(i)]) * 4 + size_t(channel < 4 ? channel : channel - 4)];
    };
    std::vector<std::array<double, 7>> codes(static_cast<size_t>(n)), codes0(static_cast<size_t>(n));
    for (int channel = 0; channel < 7; ++channel) {
      Eigen::VectorXd c0(n);
      for (Eigen::Index i = 0; i < n; ++i) c0[i] = double(byte(channel, i));
      stats.maxCodeGapBefore = std::max(stats.maxCodeGapBefore, maxGap(sys, c0));
      Eigen::VectorXd c = solveChannel(sys, c0);
      for (Eigen::Index i = 0; i < n; ++i) c[i] = std::clamp(std::round(c[i]), 0.0, 255.0);
      stats.codeMoves += polishChannel(sys, c, c0, systems.lambda, options.codeSweeps);
      for (Eigen::Index i = 0; i < n; ++i) {
        codes[size_t(i)][size_t(channel)] = c[i];
        codes0[size_t(i)][size_t(channel)] = c0[i];
      }
    }
    stats.decodedMoves += polishDecoded(sys, codes, codes0, encoded.maxLuma, irradianceRange, options);
    for (int channel = 0; channel < 7; ++channel) {
      Eigen::VectorXd c(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        c[i] = codes[size_t(i)][size_t(channel)];
        byte(channel, i) = uint8_t(c[i]);
      }
      stats.maxCodeGapAfter = std::max(stats.maxCodeGapAfter, maxGap(sys, c));
    }
  }
  return stats;
}

}  // namespace glim::cook
