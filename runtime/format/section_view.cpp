#include "runtime/format/section_view.h"

#include <algorithm>

namespace glim::format::detail {

Status SectionView::claim(uint64_t offset, uint64_t bytes, const std::string& what) {
  if (bytes == 0) {
    if (offset != 0) return error(what + ": empty data must have offset 0, found " + std::to_string(offset));
    return {};
  }
  if (offset % kSectionAlignment != 0) {
    return error(what + ": data offset " + std::to_string(offset) + " is not " +
                 std::to_string(kSectionAlignment) + "-byte aligned");
  }
  const uint64_t recordsEnd = uint64_t{count_} * recordSize_;
  if (offset < recordsEnd) {
    return error(what + ": data offset " + std::to_string(offset) + " lies inside the record array (ends at " +
                 std::to_string(recordsEnd) + ")");
  }
  // offset <= size_ < 2^32 here is not yet known; compare without overflowing.
  if (offset > size_ || bytes > size_ - offset) {
    return error(what + ": data [" + std::to_string(offset) + ", +" + std::to_string(bytes) +
                 ") runs past the section end (" + std::to_string(size_) + " bytes)");
  }
  claims_.push_back({offset, offset + bytes, what});
  return {};
}

Status SectionView::finishClaims() {
  std::sort(claims_.begin(), claims_.end(), [](const Claim& a, const Claim& b) { return a.begin < b.begin; });
  for (size_t i = 1; i < claims_.size(); ++i) {
    if (claims_[i].begin < claims_[i - 1].end) {
      return error(claims_[i].what + ": data overlaps that of " + claims_[i - 1].what);
    }
  }
  claims_.clear();
  return {};
}

Result<std::string> StringTable::get(StringRef ref, const std::string& what) const {
  if (ref == 0) return std::string();
  if (view_ == nullptr || !view_->present()) {
    return makeError(what + ": string " + std::to_string(ref) + " but the file has no STRS section");
  }
  if (ref >= view_->size()) {
    return makeError(what + ": string offset " + std::to_string(ref) + " past the string table (" +
                     std::to_string(view_->size()) + " bytes)");
  }
  // The table check guarantees the section ends with a NUL, so strlen stays inside.
  const char* s = reinterpret_cast<const char*>(view_->at(ref));
  return std::string(s);
}

}  // namespace glim::format::detail
