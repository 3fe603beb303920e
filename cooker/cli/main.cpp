// glimcook: glim's offline cooker. Dispatches to one subcommand per file.
#include <cstdio>
#include <cstring>

#include "cooker/cli/commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* usage;
};

constexpr Command kCommands[] = {
    {"inspect", glim::cli::runInspect, "inspect SCENE.gltf|.glb [--json]   what the importer sees"},
    {"bake", glim::cli::runBake, "bake SCENE -o LEVEL.glim|OUTDIR [bake options]   plan, bake and pack (glimcook bake --help)"},
    {"sweep", glim::cli::runSweep, "sweep SCENE --vary KNOB=V1,V2 --out DIR [bake options]   error against bake time, per setting"},
    {"plan", glim::cli::runPlan, "plan SCENE [--json] [bake options]   what a bake would do, why, and what it would cost"},
    {"pack", glim::cli::runPack, "pack SCENE -o LEVEL.glim [--target ios|mac|pc]   geometry, materials, instances, cameras (no baked lighting)"},
    {"shard", glim::cli::runShard, "shard init|next|run|merge DIR ...   the steps of a distributed bake (docs/distributed.md)"},
    {"verify", glim::cli::runVerify, "verify LEVEL.glim [--json]   validate a cooked level, print its sections"},
};

void printUsage(FILE* out) {
  std::fprintf(out, "usage: glimcook COMMAND ...\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %s\n", c.usage);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    printUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 1 : 0;
  }
  for (const auto& c : kCommands) {
    // Subcommands see argv[0] = their own name.
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "glimcook: unknown command '%s'\n", argv[1]);
  printUsage(stderr);
  return 1;
}
