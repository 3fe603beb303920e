// glimcook subcommands. Each returns the process exit code:
// 0 success, 1 usage error, 2 bad input (message names the file and element).
#pragma once

#include <optional>
#include <string>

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

int runInspect(int argc, char** argv);  // glimcook inspect SCENE [--json]
int runBake(int argc, char** argv);     // glimcook bake SCENE -o LEVEL.glim [options]
int runPack(int argc, char** argv);     // glimcook pack SCENE -o LEVEL.glim [--target ios|mac|pc]
int runVerify(int argc, char** argv);   // glimcook verify LEVEL.glim [--json]
int runPlan(int argc, char** argv);     // glimcook plan SCENE [--json] [bake options]
int runSweep(int argc, char** argv);    // glimcook sweep SCENE --vary KNOB=V1,V2 --out DIR [bake options]

}  // namespace glim::cli
