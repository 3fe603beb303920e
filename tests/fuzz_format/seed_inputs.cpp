#include "tests/fuzz_format/seed_inputs.h"

#include <cstdio>
#include <cstdlib>

#include "cooker/pack/encode_level.h"
#include "tests/format/sample_levels.h"

namespace glim::testing {

std::vector<std::vector<uint8_t>> makeSeedInputs() {
  std::vector<format::Level> levels = {makeMinimalLevel(), makeFullLevel(1), makeFullLevel(2)};
  format::Level mac = makeFullLevel(3);
  mac.target = format::Target::Mac;
  mac.probeGrids.clear();
  mac.skins.clear();
  levels.push_back(mac);
  std::vector<std::vector<uint8_t>> seeds;
  for (const auto& level : levels) {
    auto bytes = pack::encodeLevel(level);
    if (!bytes) {
      std::fprintf(stderr, "seed level does not encode: %s\n", bytes.message().c_str());
      std::abort();
    }
    seeds.push_back(std::move(*bytes));
  }
  return seeds;
}

}  // namespace glim::testing
