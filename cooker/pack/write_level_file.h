// Writing a .glim file so that a crash, a kill or a full disk never leaves a
// half-written level: the bytes go to a temporary file in the same folder,
// which is fsynced and then renamed over the destination (atomic on POSIX
// file systems), and the folder is fsynced so the rename itself is durable.
// A previous file at the path stays intact until the rename.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::pack {

struct WriteOptions {
  size_t chunkSize = 1u << 20;
  // Failure injection for tests: called after each chunk with the bytes written
  // so far; returning false makes the write fail there (as a full disk would).
  std::function<bool(uint64_t bytesWritten)> afterChunk;
  bool verify = true;  // read the encoded bytes back through the reader before writing
};

// Writes bytes atomically. Also removes temporaries of this path left by writers
// that were killed (their process no longer exists).
Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes, const WriteOptions& opts = {});

// encodeLevel + (verify) + writeFileAtomically.
Status writeLevelFile(const format::Level& level, const std::string& path, const WriteOptions& opts = {});

// "<path>.tmp-<pid>-<n>": the temporary names writeFileAtomically uses.
std::string temporaryPrefix(const std::string& path);

}  // namespace glim::pack
