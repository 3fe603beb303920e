// glimcook subcommands. Each returns the process exit code:
// 0 success, 1 usage error, 2 bad input (message names the file and element).
#pragma once

#include <optional>
#include <string>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"

namespace glim::cli {

// What glimcook bake, plan and sweep do first: import SCENE, print the importer's warnings, apply
// --sky/--sun and the default sky (cooker/plan/light_overrides.h). Empty after printing
// "glimcook COMMAND: <why>" when the file or the sky image cannot be read (exit code 2).
std::optional<cook::Scene> importForBake(const char* command, const std::string& path, const cook::BakeOptions& options);

int runInspect(int argc, char** argv);  // glimcook inspect SCENE [--json]
int runBake(int argc, char** argv);     // glimcook bake SCENE -o LEVEL.glim [options]
int runPack(int argc, char** argv);     // glimcook pack SCENE -o LEVEL.glim [--target ios|mac|pc]
int runVerify(int argc, char** argv);   // glimcook verify LEVEL.glim [--json]
int runPlan(int argc, char** argv);     // glimcook plan SCENE [--json] [bake options]
int runSweep(int argc, char** argv);    // glimcook sweep SCENE --vary KNOB=V1,V2 --out DIR [bake options]

}  // namespace glim::cli
