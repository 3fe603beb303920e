// Placeholder until this subcommand is built.
#include <cstdio>

#include "cooker/cli/commands.h"

namespace glim::cli {

int runVerify(int, char**) {
  std::fprintf(stderr, "glimcook verify: not built yet\n");
  return 1;
}

}  // namespace glim::cli
