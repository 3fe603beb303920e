// Builds one section: a record array followed by 16-byte aligned blobs whose
// offsets are relative to the section start. Also the string table builder.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "runtime/format/layout.h"

namespace glim::pack {

inline uint64_t alignUp(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }

class SectionBuilder {
 public:
  SectionBuilder(format::SectionId id, uint32_t recordSize, uint32_t count)
      : id_(id), recordSize_(recordSize), count_(count),
        bytes_(static_cast<size_t>(alignUp(uint64_t{recordSize} * count, format::kSectionAlignment))) {}

  template <class T>
  void setRecord(uint32_t i, const T& record) {
    static_assert(sizeof(T) <= 0xFFFF);
    std::memcpy(bytes_.data() + uint64_t{i} * recordSize_, &record, sizeof(T));
  }

  // Appends a blob; returns its offset (0 for an empty blob, as the reader requires).
  uint64_t addBlob(const void* data, size_t size) {
    if (size == 0) return 0;
    const uint64_t offset = alignUp(bytes_.size(), format::kSectionAlignment);
    bytes_.resize(static_cast<size_t>(offset + size), 0);
    std::memcpy(bytes_.data() + offset, data, size);
    return offset;
  }
  template <class V>
  uint64_t addVector(const V& v) { return addBlob(v.data(), v.size() * sizeof(typename V::value_type)); }

  format::SectionId id() const { return id_; }
  uint32_t recordSize() const { return recordSize_; }
  uint32_t count() const { return count_; }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  format::SectionId id_;
  uint32_t recordSize_;
  uint32_t count_;
  std::vector<uint8_t> bytes_;
};

// Deduplicated NUL-terminated strings; "" is always offset 0.
class StringTableBuilder {
 public:
  StringTableBuilder() { bytes_.push_back(0); count_ = 1; }
  format::StringRef add(const std::string& s) {
    if (s.empty()) return 0;
    auto it = offsets_.find(s);
    if (it != offsets_.end()) return it->second;
    const auto offset = static_cast<format::StringRef>(bytes_.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
    ++count_;
    offsets_.emplace(s, offset);
    return offset;
  }
  bool empty() const { return count_ == 1; }
  uint32_t count() const { return count_; }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
  uint32_t count_ = 0;
  std::map<std::string, format::StringRef> offsets_;
};

}  // namespace glim::pack
