// glim-make-sample NAME -o DIR: writes a bundled sample level as glTF 2.0
// (plain and Draco-compressed). Exit 0 on success, 1 on usage errors, 2 when
// the files cannot be written.
#include <cstdio>
#include <string>

#include "samples/make_sample/make_sample.h"

namespace {

void printUsage(std::FILE* to) {
  std::fprintf(to,
               "usage: glim-make-sample NAME -o DIR\n"
               "  writes DIR/NAME.gltf (+ .bin) and DIR/NAME-draco.gltf (+ .bin)\n"
               "  NAME: ");
  for (const std::string& name : glim::sample::sampleNames()) std::fprintf(to, "%s ", name.c_str());
  std::fprintf(to, "\n");
}

int usageError(const std::string& message) {
  std::fprintf(stderr, "glim-make-sample: %s\n", message.c_str());
  printUsage(stderr);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string name, dir;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      printUsage(stdout);
      return 0;
    }
    if (arg == "-o") {
      if (i + 1 >= argc) return usageError("-o needs a folder");
      if (!dir.empty()) return usageError("-o given twice");
      dir = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      return usageError("unknown option " + arg);
    } else if (name.empty()) {
      name = arg;
    } else {
      return usageError("unexpected argument " + arg);
    }
  }
  if (name.empty()) return usageError("no sample name");
  if (dir.empty()) return usageError("no output folder (-o DIR)");
  bool known = false;
  for (const std::string& n : glim::sample::sampleNames()) known = known || n == name;
  if (!known) return usageError("unknown sample '" + name + "'");

  auto written = glim::sample::writeSample(name, dir);
  if (!written) {
    std::fprintf(stderr, "glim-make-sample: %s\n", written.message().c_str());
    return 2;
  }
  for (const auto& path : *written) std::printf("wrote %s\n", path.string().c_str());
  return 0;
}
