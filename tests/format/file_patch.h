// Test helpers that edit the bytes of a .glim file: patch a field, then make
// the checksums (and the header's file size) agree again, so a test or the
// fuzzer reaches the validator behind the checksum instead of stopping at it.
// Bounds-checked: safe on arbitrary bytes.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "runtime/format/layout.h"

namespace glim::testing {

// Rewrites fileSize, every in-bounds section CRC and the header CRC; leaves bytes
// it cannot interpret (short file, bad magic, table past the end) as they are.
void refreshChecksums(std::vector<uint8_t>& bytes);

// Index of the table entry with this id, or -1.
int findSection(const std::vector<uint8_t>& bytes, format::SectionId id);
format::SectionEntry sectionEntry(const std::vector<uint8_t>& bytes, int index);
void setSectionEntry(std::vector<uint8_t>& bytes, int index, const format::SectionEntry& e);

// A file taken apart into its sections and put back together (with any header
// version): used to add sections a newer minor version would have.
struct RawSection {
  uint32_t id = 0;
  uint32_t recordSize = 0;
  uint32_t count = 0;
  std::vector<uint8_t> bytes;
};
std::vector<RawSection> splitSections(const std::vector<uint8_t>& file);
std::vector<uint8_t> assembleFile(const std::vector<RawSection>& sections, uint16_t major, uint16_t minor,
                                  uint8_t target);

template <class T>
void poke(std::vector<uint8_t>& bytes, uint64_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}
template <class T>
T peek(const std::vector<uint8_t>& bytes, uint64_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

}  // namespace glim::testing
