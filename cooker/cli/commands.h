// glimcook subcommands. Each returns the process exit code:
// 0 success, 1 usage error, 2 bad input (message names the file and element).
#pragma once

namespace glim::cli {

int runInspect(int argc, char** argv);  // glimcook inspect SCENE [--json]
int runBake(int argc, char** argv);     // glimcook bake SCENE -o LEVEL.glim [options]
int runPack(int argc, char** argv);     // glimcook pack SCENE -o LEVEL.glim [--target ios|mac|pc]
int runVerify(int argc, char** argv);   // glimcook verify LEVEL.glim [--json]
int runPlan(int argc, char** argv);     // glimcook plan SCENE [--json] [bake options]
int runSweep(int argc, char** argv);    // glimcook sweep SCENE --vary KNOB=V1,V2 --out DIR [bake options]

}  // namespace glim::cli
