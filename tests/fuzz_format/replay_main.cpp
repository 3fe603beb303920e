// Without libFuzzer: replays the seeds and a few thousand seeded random
// mutations of them through the same entry point, so the fuzz target stays
// compiled and exercised by ctest. Usage: test_format_fuzz_replay [iterations] [seed]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "runtime/format/reader.h"
#include "tests/format/file_patch.h"
#include "tests/fuzz_format/seed_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

// One of a handful of mutation kinds; the fuzz harness repairs checksums itself.
void mutate(std::vector<uint8_t>& b, std::mt19937& rng) {
  if (b.empty()) { b.push_back(static_cast<uint8_t>(rng())); return; }
  const uint32_t interesting[] = {0u, 1u, 2u, 3u, 15u, 16u, 17u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu, 0xFFFFu,
                                  0x10000u, 65535u * 3u, 1u << 24};
  const size_t at = rng() % b.size();
  switch (rng() % 6) {
    case 0: b[at] ^= static_cast<uint8_t>(1u << (rng() % 8)); break;
    case 1: b[at] = static_cast<uint8_t>(rng()); break;
    case 2:
      if (b.size() >= 4) {
        const size_t aligned = (at / 4) * 4;
        if (aligned + 4 <= b.size()) glim::testing::poke(b, aligned, interesting[rng() % std::size(interesting)]);
      }
      break;
    case 3: b.resize(at); break;
    case 4: b.insert(b.begin() + static_cast<long>(at), static_cast<size_t>(rng() % 32), static_cast<uint8_t>(rng())); break;
    default: b.erase(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(std::min(b.size(), at + rng() % 64))); break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long iterations = argc > 1 ? std::atol(argv[1]) : 4000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 12345u;
  const auto seeds = glim::testing::makeSeedInputs();
  for (const auto& s : seeds) {
    // A seed the reader rejects would make the whole replay vacuous.
    auto level = glim::format::readLevel(s.data(), s.size(), "seed.glim");
    if (!level) {
      std::fprintf(stderr, "seed does not read back: %s\n", level.message().c_str());
      return 1;
    }
    LLVMFuzzerTestOneInput(s.data(), s.size());
  }
  std::mt19937 rng(seed);
  for (long i = 0; i < iterations; ++i) {
    std::vector<uint8_t> input = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) mutate(input, rng);
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::printf("replayed %zu seeds and %ld mutations (seed %u): no crash, every accepted input round-trips\n",
              seeds.size(), iterations, seed);
  return 0;
}
