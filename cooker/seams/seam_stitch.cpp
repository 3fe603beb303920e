#include "cooker/seams/seam_stitch.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace glim::cook {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// One page's least-squares problem: D (one row per usable pair, one column per texel free to
// move) holds +weight for side A's taps and −weight for side B's; (DᵀD + λI) factorised.
struct PageSystem {
  std::vector<uint32_t> texels;  // the variables, sorted
  SparseMatrix d;
  Eigen::SimplicialLDLT<SparseMatrix> solver;
  bool solved = false;
  size_t pairs = 0, skipped = 0;
};

bool readsLitTexels(const SeamSample& s, const std::vector<uint8_t>& hasLighting) {
  for (const TexelFootprint& f : s.side)
    for (int k = 0; k < f.count; ++k)
      if (!hasLighting[f.texel[size_t(k)]]) return false;
  return true;
}

void buildPageSystem(PageSystem& sys, const SeamSamples& seams, int page, const std::vector<uint8_t>& hasLighting,
                     double lambda) {
  std::vector<const SeamSample*> usable;
  for (const SeamSample& s : seams.samples) {
    if (s.page != page) continue;
    if (readsLitTexels(s, hasLighting)) usable.push_back(&s);
    else ++sys.skipped;
  }
  for (const SeamSample* s : usable)
    for (const TexelFootprint& f : s->side)
      for (int k = 0; k < f.count; ++k) sys.texels.push_back(f.texel[size_t(k)]);
  std::sort(sys.texels.begin(), sys.texels.end());
  sys.texels.erase(std::unique(sys.texels.begin(), sys.texels.end()), sys.texels.end());
  auto variable = [&](uint32_t texel) {
    return int(std::lower_bound(sys.texels.begin(), sys.texels.end(), texel) - sys.texels.begin());
  };

  std::vector<Eigen::Triplet<double>> triplets;
  int rows = 0;
  for (const SeamSample* s : usable) {
    std::pair<int, double> row[8];
    int n = 0;
    for (int side = 0; side < 2; ++side) {
      const TexelFootprint& f = s->side[side];
      for (int k = 0; k < f.count; ++k) {
        const int v = variable(f.texel[size_t(k)]);
        const double w = side == 0 ? double(f.weight[size_t(k)]) : -double(f.weight[size_t(k)]);
        int j = 0;
        while (j < n && row[j].first != v) ++j;  // a texel both sides read (where a cut ends)
        if (j < n) row[j].second += w;
        else row[n++] = {v, w};
      }
    }
    bool any = false;
    for (int j = 0; j < n; ++j)
      if (std::fabs(row[j].second) > 1e-9) {
        triplets.emplace_back(rows, row[j].first, row[j].second);
        any = true;
      }
    rows += any;
  }
  sys.pairs = usable.size();
  if (rows == 0) return;
  const int vars = int(sys.texels.size());
  sys.d.resize(rows, vars);
  sys.d.setFromTriplets(triplets.begin(), triplets.end());
  SparseMatrix m = SparseMatrix(sys.d.transpose()) * sys.d;
  SparseMatrix identity(vars, vars);
  identity.setIdentity();
  m += lambda * identity;
  sys.solver.compute(m);
  sys.solved = sys.solver.info() == Eigen::Success;
}

// x minimising |D x|² + λ |x − x0|²: x0 + δ with (DᵀD + λI) δ = −Dᵀ D x0.
Eigen::VectorXd solveChannel(const PageSystem& sys, const Eigen::VectorXd& x0) {
  const Eigen::VectorXd rhs = -(sys.d.transpose() * (sys.d * x0));
  Eigen::VectorXd delta = sys.solver.solve(rhs);
  for (Eigen::Index i = 0; i < delta.size(); ++i)
    if (!std::isfinite(delta[i])) delta[i] = 0.0;
  return x0 + delta;
}

// ±1 code moves, texel by texel in order, while one lowers |D c|² + λ |c − c0|².
size_t polishCodes(const PageSystem& sys, Eigen::VectorXd& c, const Eigen::VectorXd& c0, double lambda, int sweeps) {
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

double maxGap(const PageSystem& sys, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = sys.d * x;
  return r.size() ? r.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace

SeamStitchStats stitchLightmapSeams(LightmapLighting& lighting, const SeamSamples& seams, const SeamStitchOptions& options,
                                    StitchedTexels* original) {
  SeamStitchStats stats;
  if (original) original->assign(lighting.sh.size(), {});
  for (size_t pg = 0; pg < lighting.sh.size(); ++pg) {
    PageSystem sys;
    buildPageSystem(sys, seams, int(pg), lighting.valid[pg], options.lambda);
    stats.pairs += sys.pairs;
    stats.skippedPairs += sys.skipped;
    if (!sys.solved) continue;
    stats.texels += sys.texels.size();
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
  return stats;
}

SeamStitchStats stitchEncodedSeams(EncodedLightmap& encoded, const std::vector<std::vector<uint8_t>>& hasLighting,
                                   const SeamSamples& seams, const SeamStitchOptions& options) {
  SeamStitchStats stats;
  for (size_t pg = 0; pg < encoded.pages.size(); ++pg) {
    PageSystem sys;
    buildPageSystem(sys, seams, int(pg), hasLighting[pg], options.lambda);
    stats.pairs += sys.pairs;
    stats.skippedPairs += sys.skipped;
    if (!sys.solved) continue;
    stats.texels += sys.texels.size();
    EncodedLightmapPage& page = encoded.pages[pg];
    const Eigen::Index n = Eigen::Index(sys.texels.size());
    // Page A's four channels, then page B's chroma and distance field (B.a is reserved).
    for (int channel = 0; channel < 7; ++channel) {
      std::vector<uint8_t>& image = channel < 4 ? page.image0 : page.image1;
      const size_t offset = size_t(channel < 4 ? channel : channel - 4);
      Eigen::VectorXd c0(n);
      for (Eigen::Index i = 0; i < n; ++i) c0[i] = double(image[size_t(sys.texels[size_t(i)]) * 4 + offset]);
      stats.maxCodeGapBefore = std::max(stats.maxCodeGapBefore, maxGap(sys, c0));
      Eigen::VectorXd c = solveChannel(sys, c0);
      for (Eigen::Index i = 0; i < n; ++i) c[i] = std::clamp(std::round(c[i]), 0.0, 255.0);
      stats.codeMoves += polishCodes(sys, c, c0, options.lambda, options.polishSweeps);
      stats.maxCodeGapAfter = std::max(stats.maxCodeGapAfter, maxGap(sys, c));
      for (Eigen::Index i = 0; i < n; ++i) image[size_t(sys.texels[size_t(i)]) * 4 + offset] = uint8_t(c[i]);
    }
  }
  return stats;
}

}  // namespace glim::cook
