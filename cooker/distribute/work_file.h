// The files of a work directory (docs/distributed.md "Work files"). Each is a 40-byte header
// then a payload:
//   magic "GLIMWORK" | version u32 | kind u32 (four letters) | key u64 (a hash of the inputs
//   the payload was made from) | payload size u64 | payload CRC-32 | header CRC-32
// all little-endian, as the .glim header (docs/format.md). Files are written atomically (a
// temporary in the same folder, fsynced, renamed: pack::writeFileAtomically), so a reader
// sees a whole file or none; a truncated, corrupted, foreign or other-kind file is refused
// with an error that names it.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "platform/result.h"

namespace glim::distribute {

constexpr uint32_t kWorkFileVersion = 1;

// Four letters, as they read in the file.
constexpr uint32_t fourCc(const char (&s)[5]) {
  return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
         uint32_t(uint8_t(s[3])) << 24;
}

enum class WorkKind : uint32_t {
  Manifest = fourCc("MANI"),       // the bake: scene, outputs, options
  State = fourCc("STAT"),          // the next step
  Capture = fourCc("CAPT"),        // a merged capture call
  Part = fourCc("PART"),           // one shard's part of a capture call
  DistanceField = fourCc("DFLD"),  // the static shadow's distance field
};
std::string kindName(WorkKind kind);  // "MANI", ...

// Writes header + payload atomically.
Status writeWorkFile(const std::string& path, WorkKind kind, uint64_t key, const std::vector<uint8_t>& payload);

// Reads and checks a work file: its payload, or an error naming the file ("DIR/x.gwk:
// truncated: 812 of 2088 bytes"). `key` must match unless `anyKey`.
Result<std::vector<uint8_t>> readWorkFile(const std::string& path, WorkKind kind, uint64_t key, bool anyKey = false);

// "%016llx"
std::string hexKey(uint64_t key);

// Little-endian payload building and reading; the reader refuses to run past the end.
class ByteWriter {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &v, sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(uint64_t(v.size()));
    const size_t at = bytes.size();
    bytes.resize(at + v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(bytes.data() + at, v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    pod(uint64_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<uint8_t> bytes;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<uint8_t>& bytes) : bytes_(bytes) {}
  template <class T>
  bool pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (bytes_.size() - at_ < sizeof(T)) return fail();
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  template <class T>
  bool array(std::vector<T>& v) {
    uint64_t n = 0;
    if (!pod(n) || n > (bytes_.size() - at_) / sizeof(T)) return fail();
    v.resize(size_t(n));
    if (n) std::memcpy(v.data(), bytes_.data() + at_, size_t(n) * sizeof(T));
    at_ += size_t(n) * sizeof(T);
    return true;
  }
  bool text(std::string& s) {
    uint64_t n = 0;
    if (!pod(n) || n > bytes_.size() - at_) return fail();
    s.assign(reinterpret_cast<const char*>(bytes_.data() + at_), size_t(n));
    at_ += size_t(n);
    return true;
  }
  bool ok() const { return ok_; }
  bool atEnd() const { return ok_ && at_ == bytes_.size(); }

 private:
  bool fail() {
    ok_ = false;
    return false;
  }
  const std::vector<uint8_t>& bytes_;
  size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace glim::distribute
