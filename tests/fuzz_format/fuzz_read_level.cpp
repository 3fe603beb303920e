// Fuzz entry point over the .glim reader. Each input is read twice: as given
// (exercising the checksum and size checks) and with its checksums repaired
// (so mutations reach the section validators). Whatever the reader accepts must
// survive a write/read round trip unchanged: a validator that lets through
// something the writer cannot reproduce is a bug too.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cooker/pack/encode_level.h"
#include "runtime/format/reader.h"
#include "tests/format/file_patch.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_read_level: %s: %s\n", what, detail.c_str());
  std::abort();
}

void readOne(const uint8_t* data, size_t size) {
  auto level = glim::format::readLevel(data, size, "fuzz.glim");
  if (!level) {
    if (level.message().rfind("fuzz.glim: ", 0) != 0) fail("error does not name the file", level.message());
    return;
  }
  auto bytes = glim::pack::encodeLevel(*level);
  if (!bytes) fail("reader accepted a level the writer refuses", bytes.message());
  auto again = glim::format::readLevel(bytes->data(), bytes->size(), "rewritten.glim");
  if (!again) fail("rewritten level does not read back", again.message());
  glim::format::Level expected = *level;
  expected.minorVersion = glim::format::kMinorVersion;  // the writer always writes its own version
  if (!(*again == expected)) fail("round trip changed the level", "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);  // libFuzzer's contract

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  readOne(data, size);
  std::vector<uint8_t> repaired(data, data + size);
  glim::testing::refreshChecksums(repaired);
  readOne(repaired.data(), repaired.size());
  return 0;
}
