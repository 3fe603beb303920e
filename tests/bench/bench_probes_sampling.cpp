// sampleProbes per call: a 32 x 8 x 32 grid, random positions inside it, with and
// without invalid probes (renormalisation costs a few more multiplies).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "runtime/math/probe_codec.h"
#include "runtime/math/probe_sampling.h"

namespace {

glim::format::ProbeGrid makeGrid(bool someInvalid) {
  glim::format::ProbeGrid g;
  g.counts = {32, 8, 32};
  g.spacing = {2.0f, 2.0f, 2.0f};
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (uint32_t i = 0; i < 32u * 8u * 32u; ++i) {
    glim::math::Sh1Rgb sh;
    sh.c[0] = glm::vec3(u(rng), u(rng), u(rng)) + 0.1f;
    sh.c[1] = sh.c[0] * (u(rng) - 0.5f);
    g.probes.push_back(glim::math::encodeProbe(sh, u(rng) < 0.5f ? 0.0f : 1.0f, !(someInvalid && i % 7 == 0)));
  }
  return g;
}

void sample(benchmark::State& state) {
  const glim::format::ProbeGrid g = makeGrid(state.range(0) != 0);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> x(0.0f, 62.0f), y(0.0f, 14.0f);
  std::vector<glm::vec3> positions(1024);
  for (glm::vec3& p : positions) p = {x(rng), y(rng), x(rng)};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(glim::math::sampleProbes(g, positions[i++ & 1023]));
  }
  state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(sample)->Arg(0)->Arg(1)->ArgNames({"someInvalid"});

}  // namespace

BENCHMARK_MAIN();
