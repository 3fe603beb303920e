// Serialises a format::Level into the bytes of a .glim file (docs/format.md).
// Refuses a Level whose parts disagree (a stream of the wrong length, a
// reference past its table) rather than writing a file the reader would reject.
#pragma once

#include <cstdint>
#include <vector>

#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::pack {

Result<std::vector<uint8_t>> encodeLevel(const format::Level& level);

}  // namespace glim::pack
