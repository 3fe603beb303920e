#include "cooker/distribute/work_file.h"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "cooker/pack/write_level_file.h"
#include "runtime/format/crc32.h"

namespace glim::distribute {

namespace {

constexpr char kMagic[8] = {'G', 'L', 'I', 'M', 'W', 'O', 'R', 'K'};
constexpr size_t kHeaderSize = 40;

template <class T>
T readLe(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

std::string kindName(WorkKind kind) {
  const uint32_t k = uint32_t(kind);
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = char((k >> (8 * i)) & 0xFF);
    s[size_t(i)] = c >= 32 && c < 127 ? c : '?';
  }
  return s;
}

std::string hexKey(uint64_t key) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(key));
  return b;
}

Status writeWorkFile(const std::string& path, WorkKind kind, uint64_t key, const std::vector<uint8_t>& payload) {
  uint8_t header[kHeaderSize];
  const uint32_t version = kWorkFileVersion, fourcc = uint32_t(kind);
  const uint64_t size = payload.size();
  const uint32_t crc = format::crc32(payload.data(), payload.size());
  std::memcpy(header, kMagic, 8);
  std::memcpy(header + 8, &version, 4);
  std::memcpy(header + 12, &fourcc, 4);
  std::memcpy(header + 16, &key, 8);
  std::memcpy(header + 24, &size, 8);
  std::memcpy(header + 32, &crc, 4);
  const uint32_t headerCrc = format::crc32(header, 36);
  std::memcpy(header + 36, &headerCrc, 4);
  std::vector<uint8_t> bytes(kHeaderSize + payload.size());
  std::memcpy(bytes.data(), header, kHeaderSize);
  if (!payload.empty()) std::memcpy(bytes.data() + kHeaderSize, payload.data(), payload.size());
  pack::WriteOptions wo;
  wo.verify = false;
  return pack::writeFileAtomically(path, bytes, wo);
}

Result<std::vector<uint8_t>> readWorkFile(const std::string& path, WorkKind kind, uint64_t key, bool anyKey) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path + ": missing (" + std::strerror(errno) + ")");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderSize) {
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 8) != 0)
      return makeError(path + ": not a glim work file (no GLIMWORK magic)");
    return makeError(path + ": truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the " +
                     std::to_string(kHeaderSize) + "-byte header");
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return makeError(path + ": not a glim work file (no GLIMWORK magic)");
  const uint8_t* h = bytes.data();
  if (readLe<uint32_t>(h + 36) != format::crc32(h, 36)) return makeError(path + ": header checksum mismatch (corrupted)");
  const uint32_t version = readLe<uint32_t>(h + 8);
  if (version != kWorkFileVersion)
    return makeError(path + ": work file version " + std::to_string(version) + ", this glimcook reads version " +
                     std::to_string(kWorkFileVersion));
  const uint32_t fileKind = readLe<uint32_t>(h + 12);
  if (fileKind != uint32_t(kind))
    return makeError(path + ": a " + kindName(WorkKind(fileKind)) + " file where a " + kindName(kind) + " file belongs");
  const uint64_t fileKey = readLe<uint64_t>(h + 16);
  if (!anyKey && fileKey != key)
    return makeError(path + ": made from other inputs (key " + hexKey(fileKey) + ", this step's is " + hexKey(key) +
                     "): a file of another bake");
  const uint64_t size = readLe<uint64_t>(h + 24);
  if (bytes.size() - kHeaderSize < size)
    return makeError(path + ": truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(kHeaderSize + size) +
                     " bytes");
  if (bytes.size() - kHeaderSize > size)
    return makeError(path + ": " + std::to_string(bytes.size()) + " bytes where the header says " +
                     std::to_string(kHeaderSize + size) + " (bytes appended)");
  std::vector<uint8_t> payload(bytes.begin() + long(kHeaderSize), bytes.end());
  if (readLe<uint32_t>(h + 32) != format::crc32(payload.data(), payload.size()))
    return makeError(path + ": payload checksum mismatch (corrupted)");
  return payload;
}

}  // namespace glim::distribute
