// Placeholder until this subcommand is built.
#include <cstdio>

#include "cooker/cli/commands.h"

namespace glim::cli {

int runInspect(int, char**) {
  std::fprintf(stderr, "glimcook inspect: not built yet\n");
  return 1;
}

}  // namespace glim::cli
