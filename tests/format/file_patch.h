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
