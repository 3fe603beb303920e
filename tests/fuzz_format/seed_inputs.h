// The fuzz seeds: encoded sample levels (full, minimal, several random fills,
// one per target). Used by the corpus writer and by the replay driver.
#pragma once

#include <cstdint>
#include <vector>

namespace glim::testing {

std::vector<std::vector<uint8_t>> makeSeedInputs();

}  // namespace glim::testing
