// Without libFuzzer: replays the seed inputs given on the command line (files
// or folders) and a fixed number of seeded random mutations of each, through
// the same LLVMFuzzerTestOneInput, so the entry point stays built and run in CI.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<uint8_t> readFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A few libFuzzer-like mutations: flip, overwrite with an "interesting" byte,
// erase a range, duplicate a range, insert digits (JSON numbers).
void mutate(std::vector<uint8_t>& b, std::mt19937& rng) {
  const int steps = 1 + int(rng() % 4);
  for (int s = 0; s < steps && !b.empty(); ++s) {
    const size_t at = rng() % b.size();
    switch (rng() % 5) {
      case 0: b[at] ^= uint8_t(1u << (rng() % 8)); break;
      case 1: { const uint8_t v[] = {0, 0xff, 0x7f, 0x80, '"', '[', '{', '-', '9'}; b[at] = v[rng() % sizeof v]; break; }
      case 2: b.erase(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(std::min(b.size(), at + 1 + rng() % 16))); break;
      case 3: { const size_t len = std::min(b.size() - at, size_t(1 + rng() % 32));
                std::vector<uint8_t> chunk(b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(at + len));
                b.insert(b.begin() + std::ptrdiff_t(rng() % b.size()), chunk.begin(), chunk.end()); break; }
      default: { const char* d[] = {"0", "-1", "4294967295", "1e308", "65535", "2147483648"};
                 const std::string v = d[rng() % 6]; b.insert(b.begin() + std::ptrdiff_t(at), v.begin(), v.end()); break; }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::vector<uint8_t>> seeds;
  int mutationsPerSeed = 500;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--mutations=", 0) == 0) { mutationsPerSeed = std::atoi(arg.c_str() + 12); continue; }
    std::error_code ec;
    if (std::filesystem::is_directory(arg, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(arg))
        if (e.is_regular_file()) seeds.push_back(readFile(e.path()));
    } else if (std::filesystem::is_regular_file(arg, ec)) {
      seeds.push_back(readFile(arg));
    }
  }
  if (seeds.empty()) {
    std::fprintf(stderr, "usage: fuzz_import_replay SEED_FILE_OR_DIR... [--mutations=N]\n");
    return 1;
  }
  std::mt19937 rng(12345);  // fixed: the same inputs every run
  size_t runs = 0;
  for (const auto& s : seeds) {
    LLVMFuzzerTestOneInput(s.data(), s.size());
    ++runs;
    for (int m = 0; m < mutationsPerSeed; ++m) {
      std::vector<uint8_t> b = s;
      mutate(b, rng);
      LLVMFuzzerTestOneInput(b.data(), b.size());
      ++runs;
    }
  }
  std::printf("fuzz_import_replay: %zu seeds, %zu inputs, no crash\n", seeds.size(), runs);
  return 0;
}
