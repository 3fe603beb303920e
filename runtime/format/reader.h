// Reading a .glim level: every byte is validated (header, section table,
// checksums, alignment, overlaps, counts and their size arithmetic, enums,
// cross references, index ranges, strings) before any of it is decoded into a
// Level. Whatever the input, the reader never reads outside [bytes, bytes+size)
// and never allocates more than the file's own size in decoded data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::format {

// What the file's table says, for tools (glimcook verify) and for tests.
struct SectionInfo {
  uint32_t id = 0;          // fourcc
  uint64_t offset = 0;
  uint64_t size = 0;
  uint32_t count = 0;
  uint32_t recordSize = 0;
  bool skipped = false;     // unknown id from a newer minor version: validated for bounds, not decoded
};
struct LevelFileInfo {
  uint16_t major = 0;
  uint16_t minor = 0;
  Target target = Target::Pc;
  uint64_t fileSize = 0;
  std::vector<SectionInfo> sections;
};

std::string sectionName(uint32_t id);  // "MESH", or "0x12345678" when not printable

// `name` prefixes every error message ("level.glim: section PRIM: record 3: ...").
Result<Level> readLevel(const uint8_t* bytes, size_t size, const std::string& name,
                        LevelFileInfo* info = nullptr);

// Reads the whole file, then readLevel(). Errors name the path.
Result<Level> loadLevelFile(const std::string& path, LevelFileInfo* info = nullptr);

}  // namespace glim::format
