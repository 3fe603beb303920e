// Throughput of the .glim checksum, validating reader and writer, on a level
// with a 2048^2 texture chain, a 1024^2 lightmap page and 200k vertices:
//   build/bin/bench_format_read
#include <benchmark/benchmark.h>

#include <random>

#include "cooker/pack/encode_level.h"
#include "runtime/format/crc32.h"
#include "runtime/format/reader.h"
#include "tests/format/sample_levels.h"

namespace {

using namespace glim::format;

const std::vector<uint8_t>& bigFile() {
  static const std::vector<uint8_t> bytes = [] {
    Level level = glim::testing::makeFullLevel(1);
    std::mt19937 rng(1);
    Texture t;
    t.name = "big";
    t.width = t.height = 2048;
    t.mipCount = fullMipCount(2048, 2048);
    t.rgba.resize(static_cast<size_t>(mipChainBytes(2048, 2048, t.mipCount)));
    for (auto& b : t.rgba) b = static_cast<uint8_t>(rng());
    level.textures.push_back(std::move(t));
    LightmapPage page;
    page.width = page.height = 1024;
    page.image0.assign(1024 * 1024 * 4, 100);
    page.image1.assign(1024 * 1024 * 4, 50);
    level.lightmapPages.push_back(std::move(page));
    Primitive p;
    p.vertexCount = 200000;
    p.flags = kPrimHasNormals | kPrimHasUv0 | kPrimHasUv1 | kPrimIndices32;
    p.positions.assign(size_t{p.vertexCount} * 8, 1);
    p.normals.assign(size_t{p.vertexCount} * 4, 2);
    p.uv0.assign(size_t{p.vertexCount} * 4, 3);
    p.uv1.assign(size_t{p.vertexCount} * 4, 4);
    for (uint32_t i = 0; i < 600000; ++i) p.indices32.push_back(rng() % p.vertexCount);
    Mesh m;
    m.name = "big";
    m.primitives.push_back(std::move(p));
    level.meshes.push_back(std::move(m));
    return *glim::pack::encodeLevel(level);
  }();
  return bytes;
}

void BM_Crc32(benchmark::State& state) {
  const auto& b = bigFile();
  for (auto _ : state) benchmark::DoNotOptimize(crc32(b.data(), b.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(b.size()));
}
BENCHMARK(BM_Crc32)->Unit(benchmark::kMillisecond);

void BM_ReadLevel(benchmark::State& state) {
  const auto& b = bigFile();
  for (auto _ : state) {
    auto level = readLevel(b.data(), b.size(), "big.glim");
    if (!level) state.SkipWithError(level.message().c_str());
    benchmark::DoNotOptimize(level);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(b.size()));
}
BENCHMARK(BM_ReadLevel)->Unit(benchmark::kMillisecond);

void BM_EncodeLevel(benchmark::State& state) {
  const auto& b = bigFile();
  auto level = readLevel(b.data(), b.size(), "big.glim");
  for (auto _ : state) benchmark::DoNotOptimize(glim::pack::encodeLevel(*level));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(b.size()));
}
BENCHMARK(BM_EncodeLevel)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
