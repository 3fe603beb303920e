// Convergence of the bounces (docs/bake.md "Convergence of the bounces"): the passes are a
// Neumann series whose increments, once the light has spread, shrink by a nearly constant
// ratio r per pass. Two decisions on a series of pass energies, kept apart from the passes
// so that they can be tested on their own:
//   - the geometric tail Σ_{k>n} r^(k−n)·Δ_n = Δ_n·r/(1−r), with a bound on its error, where
//     the ratio has settled — and no tail where it has not;
//   - how many rays a pass that sees only reflected light needs, from its predicted energy.
#pragma once

#include <vector>

namespace glim::cook {

struct TailEstimate {
  bool extrapolate = false;
  double ratio = 0.0;        // r: the last ratio of successive increments
  double tailFactor = 0.0;   // tail = tailFactor × the last increment (r/(1−r))
  double boundFactor = 0.0;  // |error of the tail| ≤ boundFactor × the last increment
  double ratioHigh = 0.0;    // the highest later ratio the bound allows for
  bool underCeiling = false; // a rising or unsettled ratio bounded by the scene's ceiling (below)
  const char* why = "";      // why there is no tail ("" when there is one)
};

// Ratios closer than this are the same ratio for the rising and settling tests (the noise of
// a pass's energy summed over an instance's texels is about this size).
constexpr double kRatioNoise = 1e-3;
// The least change of the ratio the bound allows for, when the last two ratios agree exactly.
constexpr double kRatioFloor = 1e-4;
// Tails are added only while the ratio moves by less than this per pass, and when the bound
// leaves it below 1.
constexpr double kMaxRatioChange = 0.05;
// The ratio's own changes must shrink at least this fast (a geometric approach to the limit).
constexpr double kMaxSettleRate = 0.75;
// Increments of the series the estimate reads: the last four (three ratios).
constexpr int kTailWindow = 4;

// `increments`: one group's energy per bounce pass (pass 2 on; pass 1 holds the emitters
// themselves and is not part of the geometric regime). The tail is extrapolated when the last
// kTailWindow increments are positive, their three ratios below 1, not increasing (beyond
// kRatioNoise), their changes settling (each change at most kMaxSettleRate of the one before,
// or below kRatioNoise), the last change at most kMaxRatioChange, and r + D < 1 below.
// The bound assumes that every later ratio lies within D of the last, D = the last change of
// the ratio × max(1, q/(1−q)) (q = how fast the changes shrink: what a geometric approach to
// the limit still moves), at least kRatioFloor: then the true tail lies within
// Δ_n·D/((1−r)(1−r−D)) of Δ_n·r/(1−r).
//
// `ceiling` (0 = none): the highest ratio the scene's settled series allow for (the largest
// ratioHigh of the series extrapolated without one). Where the light of one part of the scene
// keeps feeding another, every part's ratio tends to the transport's dominant eigenvalue, and
// a part that starts lower approaches it from below, slowly and through the noise of its sums
// (a corner instance of a grid, a statue in a bright room): its ratio rises, or wanders by
// more than kRatioNoise, for many passes. Such a series — still shrinking, its last change at
// most kMaxRatioChange, its last ratio at most kMaxRatioChange below the ceiling and at most
// kRatioNoise above it — gets the tail at its last ratio (an underestimate while the ratio
// rises: it never adds more than the light still to come when the ratio only rises toward the
// ceiling) with a bound that covers every later ratio in [r₃ − max(d, kRatioFloor),
// max(ceiling, r₃)]. The ceiling rests on the Collatz–Wielandt bound: under a nonnegative
// transport the largest ratio of successive increments over the points never grows from one
// pass to the next. The settled series' highest ratio stands in for that maximum (the points'
// own ratios are noise at these ray counts), so it is an estimate, not a proof; the bake's
// deviation term (Σ|Eₙ − r·Eₙ₋₁| over an instance's points) catches points that decay otherwise,
// and a ceiling raised by a noisy series only widens the bounds.
TailEstimate estimateTail(const std::vector<double>& increments, double ceiling = 0.0);

// Every series of one colour channel of a scene (one per instance): estimateTail on each, then
// once more, with the largest ratioHigh of those extrapolated as the ceiling, on each that was
// refused.
std::vector<TailEstimate> estimateSceneTails(const std::vector<std::vector<double>>& series);

// Share of the first pass's rays for a pass that sees only reflected light:
// laterPassRays × (the previous pass's energy / the brightest direct pass's energy) — the
// pass carries at most the previous pass's energy, and its error scales with its energy —
// clamped to [1/16, 1]. laterPassRays ≥ 1 = every pass as the first (the plain series).
double laterPassShare(double laterPassRays, double previousEnergy, double directEnergy);

// Hemisphere rows (3R² rays) or cube resolution for a pass with `share` of the first pass's
// rays: round(first·√share), at least first/4 and 4 (or `first` when it is smaller).
int laterPassResolution(int first, double share);

}  // namespace glim::cook
