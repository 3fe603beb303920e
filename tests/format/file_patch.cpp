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

std::vector<RawSection> splitSections(const std::vector<uint8_t>& file) {
  std::vector<RawSection> out;
  const auto h = peek<FileHeader>(file, 0);
  for (uint32_t i = 0; i < h.sectionCount; ++i) {
    const SectionEntry e = sectionEntry(file, static_cast<int>(i));
    out.push_back({e.id, e.recordSize, e.count,
                   std::vector<uint8_t>(file.begin() + static_cast<long>(e.offset),
                                        file.begin() + static_cast<long>(e.offset + e.size))});
  }
  return out;
}

std::vector<uint8_t> assembleFile(const std::vector<RawSection>& sections, uint16_t major, uint16_t minor,
                                  uint8_t target) {
  auto align = [](uint64_t v) { return (v + kSectionAlignment - 1) / kSectionAlignment * kSectionAlignment; };
  uint64_t cursor = align(sizeof(FileHeader) + sections.size() * sizeof(SectionEntry));
  std::vector<SectionEntry> table;
  for (const auto& s : sections) {
    table.push_back({s.id, s.recordSize, cursor, s.bytes.size(), s.count, 0});
    cursor = align(cursor + s.bytes.size());
  }
  std::vector<uint8_t> file(static_cast<size_t>(cursor), 0);
  for (size_t i = 0; i < sections.size(); ++i) {
    std::memcpy(file.data() + table[i].offset, sections[i].bytes.data(), sections[i].bytes.size());
    setSectionEntry(file, static_cast<int>(i), table[i]);
  }
  FileHeader h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.major = major;
  h.minor = minor;
  h.target = target;
  h.sectionCount = static_cast<uint32_t>(sections.size());
  h.headerSize = sizeof(FileHeader);
  h.sectionTableOffset = sizeof(FileHeader);
  poke(file, 0, h);
  refreshChecksums(file);
  return file;
}

}  // namespace glim::testing
