// Writes the fuzz seed corpus (encoded sample levels) into a folder:
//   glim_format_corpus DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "tests/fuzz_format/seed_inputs.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: glim_format_corpus DIR\n");
    return 1;
  }
  const auto seeds = glim::testing::makeSeedInputs();
  for (size_t i = 0; i < seeds.size(); ++i) {
    const std::string path = std::string(argv[1]) + "/seed-" + std::to_string(i) + ".glim";
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(seeds[i].data()), static_cast<std::streamsize>(seeds[i].size()));
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", path.c_str());
      return 2;
    }
  }
  std::printf("wrote %zu seeds to %s\n", seeds.size(), argv[1]);
  return 0;
}
