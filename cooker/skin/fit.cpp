#include "cooker/skin/fit.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Core>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

namespace glim::cook::skin {
namespace {

using DirectD = DirectApproxParamsT<double>;
using IndirectD = IndirectApproxParamsT<double>;

struct FitD {
  DirectD direct;
  IndirectD indirect;
};

template <class To, class From>
glm::vec<3, To> cast3(const glm::vec<3, From>& v) { return glm::vec<3, To>(v); }

template <class To, class From>
DirectApproxParamsT<To> castDirect(const DirectApproxParamsT<From>& p) {
  DirectApproxParamsT<To> o;
  o.tScale = cast3<To>(p.tScale);         o.tBias = cast3<To>(p.tBias);
  o.lowerScale = cast3<To>(p.lowerScale); o.lowerBias = cast3<To>(p.lowerBias);
  o.upperScale = cast3<To>(p.upperScale); o.upperBias = cast3<To>(p.upperBias);
  o.lerpScale = cast3<To>(p.lerpScale);   o.lerpBias = cast3<To>(p.lerpBias);
  o.curve1Scale = cast3<To>(p.curve1Scale); o.curve1Bias = cast3<To>(p.curve1Bias);
  return o;
}

template <class To, class From>
IndirectApproxParamsT<To> castIndirect(const IndirectApproxParamsT<From>& p) {
  IndirectApproxParamsT<To> o;
  o.zh0RSlope = To(p.zh0RSlope);
  o.zh0Ramp = glm::vec<2, To>(p.zh0Ramp);
  o.zh0Scale = cast3<To>(p.zh0Scale);
  o.zh0Bias = cast3<To>(p.zh0Bias);
  o.zh1Ramp = To(p.zh1Ramp);
  o.zh1LowerScale = cast3<To>(p.zh1LowerScale);
  o.zh1LowerBias = cast3<To>(p.zh1LowerBias);
  o.zh1Upper = cast3<To>(p.zh1Upper);
  return o;
}

// A block: pointers to the parameters it owns and the residuals it moves,
// grouped by channel (residuals(fit)[channel][sample]).
struct Block {
  std::string name;
  std::vector<double*> (*params)(FitD&, int channel);
  int channel = 0;  // for single-channel blocks; ZH1 uses -1 (all three)
  std::function<std::vector<std::vector<double>>(const FitD&)> residuals;
};

std::vector<double*> directParams(FitD& f, int k) {
  DirectD& d = f.direct;
  return {&d.tScale[k], &d.tBias[k], &d.lowerScale[k], &d.lowerBias[k], &d.upperScale[k],
          &d.upperBias[k], &d.lerpScale[k], &d.lerpBias[k], &d.curve1Scale[k], &d.curve1Bias[k]};
}

std::vector<double*> zh0Params(FitD& f, int k) {
  IndirectD& i = f.indirect;
  double* shape = k == 0 ? &i.zh0RSlope : &i.zh0Ramp[k - 1];
  return {shape, &i.zh0Scale[k], &i.zh0Bias[k]};
}

std::vector<double*> zh1Params(FitD& f, int) {
  IndirectD& i = f.indirect;
  std::vector<double*> p{&i.zh1Ramp};
  for (int k = 0; k < 3; ++k) {
    p.push_back(&i.zh1LowerScale[k]);
    p.push_back(&i.zh1LowerBias[k]);
    p.push_back(&i.zh1Upper[k]);
  }
  return p;
}

double normalisedRadiusD(double radiusMm) {
  return (radiusMm - kMinRadiusMm) / (kMaxRadiusMm - kMinRadiusMm);
}

struct Score {
  std::vector<double> max, mean;
};

Score score(const std::vector<std::vector<double>>& residuals) {
  Score s;
  for (const auto& channel : residuals) {
    double mx = 0.0, sum = 0.0;
    for (double e : channel) {
      mx = std::max(mx, std::abs(e));
      sum += std::abs(e);
    }
    s.max.push_back(mx);
    s.mean.push_back(channel.empty() ? 0.0 : sum / double(channel.size()));
  }
  return s;
}

// True when `b` is no worse than `a` on every channel, max and mean, and
// strictly better somewhere.
bool dominates(const Score& b, const Score& a) {
  bool better = false;
  for (size_t k = 0; k < a.max.size(); ++k) {
    if (b.max[k] > a.max[k] || b.mean[k] > a.mean[k]) return false;
    if (b.max[k] < a.max[k] || b.mean[k] < a.mean[k]) better = true;
  }
  return better;
}

double combined(const Score& s, const Score& ref) {
  double c = 0.0;
  for (size_t k = 0; k < s.max.size(); ++k) {
    c += s.max[k] / std::max(ref.max[k], 1e-12) + s.mean[k] / std::max(ref.mean[k], 1e-12);
  }
  return c;
}

// Eigen's LM functor: residuals sign(e) |e|^(p/2), so the solve minimises sum |e|^p.
struct BlockFunctor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const Block* block = nullptr;
  FitD base;
  int power = 2;
  int inputCount = 0;
  int valueCount = 0;
  long* evaluations = nullptr;

  int inputs() const { return inputCount; }
  int values() const { return valueCount; }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& out) const {
    FitD f = base;
    std::vector<double*> p = block->params(f, block->channel);
    for (int i = 0; i < inputCount; ++i) *p[i] = x[i];
    int n = 0;
    for (const auto& channel : block->residuals(f)) {
      for (double e : channel) {
        out[n++] = power == 2 ? e : std::copysign(std::pow(std::abs(e), 0.5 * power), e);
      }
    }
    ++*evaluations;
    return 0;
  }
};

void fitBlock(const Block& block, FitD& fit, const FitOptions& options, FitBlockReport& report) {
  const Score startScore = score(block.residuals(fit));
  FitD best = fit;
  Score bestScore = startScore;
  FitD current = fit;
  std::vector<int> powers{2};
  if (options.minimaxPower > 2) powers.push_back(options.minimaxPower);
  for (size_t stage = 0; stage < powers.size(); ++stage) {
    BlockFunctor functor;
    functor.block = &block;
    functor.base = current;
    functor.power = powers[stage];
    std::vector<double*> p = block.params(current, block.channel);
    functor.inputCount = int(p.size());
    functor.valueCount = 0;
    for (const auto& channel : block.residuals(current)) functor.valueCount += int(channel.size());
    functor.evaluations = &report.evaluations;
    Eigen::VectorXd x(functor.inputCount);
    for (int i = 0; i < functor.inputCount; ++i) x[i] = *p[i];

    Eigen::NumericalDiff<BlockFunctor> diff(functor, 1e-10);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<BlockFunctor>> lm(diff);
    lm.parameters.maxfev = options.maxEvaluations;
    lm.parameters.xtol = 1e-12;
    lm.parameters.ftol = 1e-14;
    lm.minimize(x);

    for (int i = 0; i < functor.inputCount; ++i) *p[i] = x[i];
    const Score s = score(block.residuals(current));
    if (dominates(s, startScore) && combined(s, startScore) < combined(bestScore, startScore)) {
      best = current;
      bestScore = s;
      report.stage = int(stage) + 1;
      report.improved = true;
    }
  }
  fit = best;
}

}  // namespace

SkinFit fitSkinApproximation(const ReferenceSamples& reference, const SkinFit& start,
                             const FitOptions& options, FitReport* report) {
  const SampleGrid& g = reference.grid;
  std::vector<double> xs, ss;
  for (double nl : g.ndotl) xs.push_back(nl * 0.5 + 0.5);
  for (double r : g.radiiMm) ss.push_back(normalisedRadiusD(r));

  auto directResiduals = [&](int k) {
    return [&, k](const FitD& f) {
      std::vector<std::vector<double>> out(1);
      out[0].reserve(ss.size() * xs.size());
      for (size_t j = 0; j < ss.size(); ++j) {
        for (size_t i = 0; i < xs.size(); ++i) {
          out[0].push_back(evalDirectForm(f.direct, xs[i], ss[j])[k] - reference.directAt(j, i)[k]);
        }
      }
      return out;
    };
  };
  auto zh0Residuals = [&](int k) {
    return [&, k](const FitD& f) {
      std::vector<std::vector<double>> out(1);
      for (size_t j = 0; j < ss.size(); ++j) {
        out[0].push_back(evalIndirectForm(f.indirect, ss[j]).zh0[k] - reference.zonal[j].zh0[k]);
      }
      return out;
    };
  };
  auto zh1Residuals = [&](const FitD& f) {
    std::vector<std::vector<double>> out(3);
    for (size_t j = 0; j < ss.size(); ++j) {
      const glm::dvec3 z = evalIndirectForm(f.indirect, ss[j]).zh1;
      for (int k = 0; k < 3; ++k) out[k].push_back(z[k] - reference.zonal[j].zh1[k]);
    }
    return out;
  };

  const char* rgb[3] = {"R", "G", "B"};
  std::vector<Block> blocks;
  for (int k = 0; k < 3; ++k) {
    blocks.push_back({std::string("direct ") + rgb[k], directParams, k, directResiduals(k)});
  }
  for (int k = 0; k < 3; ++k) {
    blocks.push_back({std::string("zh0 ") + rgb[k], zh0Params, k, zh0Residuals(k)});
  }
  blocks.push_back({"zh1 RGB", zh1Params, -1, zh1Residuals});

  FitD fit{castDirect<double>(start.direct), castIndirect<double>(start.indirect)};
  FitReport local;
  for (const Block& block : blocks) {
    FitBlockReport b;
    b.name = block.name;
    fitBlock(block, fit, options, b);
    local.blocks.push_back(b);
  }
  SkinFit out{castDirect<float>(fit.direct), castIndirect<float>(fit.indirect)};
  if (report) {
    local.start = measureApproximationError(start, reference);
    local.fitted = measureApproximationError(out, reference);
    *report = local;
  }
  return out;
}

SampleGrid fitGrid(const FitOptions& options) {
  SampleGrid g = uniformRadiusGrid(options.radii, options.ndotls);
  const SampleGrid c = uniformCurvatureGrid(options.curvatureRadii, 1);
  g.radiiMm.insert(g.radiiMm.end(), c.radiiMm.begin(), c.radiiMm.end());
  std::sort(g.radiiMm.begin(), g.radiiMm.end());
  g.radiiMm.erase(std::unique(g.radiiMm.begin(), g.radiiMm.end(),
                              [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                  g.radiiMm.end());
  return g;
}

SkinFit fitSkinApproximation(const SkinProfile& profile, const FitOptions& options,
                             FitReport* report) {
  const ReferenceSamples reference =
      sampleReference(profile, options.convention, fitGrid(options), options.quadrature);
  return fitSkinApproximation(reference, handFit(), options, report);
}

}  // namespace glim::cook::skin
