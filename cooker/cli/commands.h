// glimcook subcommands. Each returns the process exit code:
// 0 success, 1 usage error, 2 bad input (message names the file and element).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cooker/bake/bake_level.h"
#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"

namespace glim::cli {

// What glimcook bake, plan and sweep do first: import SCENE, print the importer's warnings, apply
// --sky/--sun and the default sky (cooker/plan/light_overrides.h), then decide lightmap or probes
// per instance and generate the missing lightmap UVs (cooker/plan/lightmap_policy.h; `printUnwrap`
// prints a line per unwrapped mesh). Empty after printing "glimcook COMMAND: <why>", with
// `exitCode` 2 when a file cannot be read and 1 when the options cannot be carried out.
std::optional<cook::Scene> importForBake(const char* command, const std::string& path, const cook::BakeOptions& options,
                                         bool printUnwrap, int& exitCode);

// glimcook bake's outputs: LEVEL.glim for one target, OUTDIR/SCENE-TARGET.glim (the folder
// created) for several.
Status bakeOutputs(const std::string& scenePath, const std::string& outPath, const cook::BakeOptions& options,
                   std::vector<std::string>& outputs);
// The bake options of argv[first..] as given, less those of the distributed protocol itself
// (--work-dir, --shards, --resume) and --threads: what a work directory's manifest keeps.
std::vector<std::string> manifestArgs(int argc, char** argv, int first);
// What glimcook bake prints about a level it wrote.
void printBakeReport(const std::string& outPath, const format::Level& level, const cook::BakeReport& report,
                     const cook::BakeOptions& options);
// glimcook bake --work-dir DIR [--shards N] [--resume]: the whole protocol with local workers.
int runDistributedBake(const std::string& scenePath, const std::vector<std::string>& outputs,
                       const std::vector<std::string>& args, const cook::BakeOptions& options);

int runInspect(int argc, char** argv);  // glimcook inspect SCENE [--json]
int runBake(int argc, char** argv);     // glimcook bake SCENE -o LEVEL.glim [options]
int runPack(int argc, char** argv);     // glimcook pack SCENE -o LEVEL.glim [--target ios|mac|pc]
int runVerify(int argc, char** argv);   // glimcook verify LEVEL.glim [--json]
int runPlan(int argc, char** argv);     // glimcook plan SCENE [--json] [bake options]
int runSweep(int argc, char** argv);    // glimcook sweep SCENE --vary KNOB=V1,V2 --out DIR [bake options]
int runShard(int argc, char** argv);    // glimcook shard init|next|run|merge DIR ...

}  // namespace glim::cli
