#include "tests/format/file_patch.h"

#include "runtime/format/crc32.h"

namespace glim::testing {

using namespace format;

void refreshChecksums(std::vector<uint8_t>& bytes) {
  if (bytes.size() < sizeof(FileHeader) || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return;
  FileHeader h;
  std::memcpy(&h, bytes.data(), sizeof h);
  h.fileSize = bytes.size();
  const uint64_t tableEnd = uint64_t{h.sectionTableOffset} + uint64_t{h.sectionCount} * sizeof(SectionEntry);
  if (h.sectionCount > kMaxSections || tableEnd > bytes.size()) {
    std::memcpy(bytes.data(), &h, sizeof h);
    return;
  }
  for (uint32_t i = 0; i < h.sectionCount; ++i) {
    const uint64_t at = h.sectionTableOffset + uint64_t{i} * sizeof(SectionEntry);
    SectionEntry e;
    std::memcpy(&e, bytes.data() + at, sizeof e);
    if (e.offset <= bytes.size() && e.size <= bytes.size() - e.offset) {
      e.crc = crc32(bytes.data() + e.offset, static_cast<size_t>(e.size));
      std::memcpy(bytes.data() + at, &e, sizeof e);
    }
  }
  std::memcpy(bytes.data(), &h, sizeof h);
  uint32_t crc = crc32(bytes.data(), kHeaderCrcOffset);
  crc = crc32(bytes.data() + h.sectionTableOffset, static_cast<size_t>(tableEnd - h.sectionTableOffset), crc);
  std::memcpy(bytes.data() + kHeaderCrcOffset, &crc, sizeof crc);
}

int findSection(const std::vector<uint8_t>& bytes, SectionId id) {
  const auto h = peek<FileHeader>(bytes, 0);
  for (uint32_t i = 0; i < h.sectionCount; ++i) {
    if (sectionEntry(bytes, static_cast<int>(i)).id == static_cast<uint32_t>(id)) return static_cast<int>(i);
  }
  return -1;
}

SectionEntry sectionEntry(const std::vector<uint8_t>& bytes, int index) {
  return peek<SectionEntry>(bytes, sizeof(FileHeader) + static_cast<uint64_t>(index) * sizeof(SectionEntry));
}

void setSectionEntry(std::vector<uint8_t>& bytes, int index, const SectionEntry& e) {
  poke(bytes, sizeof(FileHeader) + static_cast<uint64_t>(index) * sizeof(SectionEntry), e);
}

}  // namespace glim::testing
