// A work directory's manifest and state, and one step of the protocol (docs/distributed.md).
//   manifest.gwk   the bake: scene path, output paths, the bake options as given, shards
//   state.gwk      the next operation to run (or done), written by merges only
//   calls/*.gwk    merged capture calls and their shards' parts, named by their key
//   df/*.gwk       distance fields, named by their key
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cooker/bake/bake_level.h"
#include "cooker/distribute/step_session.h"
#include "platform/result.h"

namespace glim::distribute {

struct Manifest {
  std::string scene;                 // absolute path of the glTF
  std::vector<std::string> outputs;  // one .glim per target, absolute
  std::vector<std::string> args;     // bake options as given (parsed by cooker/plan/option_table.h)
  int shards = 1;                    // shards of each capture step
  uint64_t key() const;              // hash of all of the above
};

Status writeManifest(const std::string& dir, const Manifest& manifest);
Result<Manifest> readManifest(const std::string& dir);

struct StepState {
  WorkOp op;              // the next operation (Kind::Done: the levels are written)
  int width = 1;          // processes it takes: the manifest's shards for a capture, else 1
  uint64_t manifest = 0;  // Manifest::key() of the bake it belongs to
};

Status writeState(const std::string& dir, const StepState& state);
Result<StepState> readState(const std::string& dir);

// "7 3 pass 2 round 1": ordinal, width, label ("done" when done).
std::string describeStep(const StepState& state);

struct StepOutcome {
  bool completed = false;  // Run of the pack step: the levels are in `levels`
  StepBoundary boundary;   // otherwise: where the replay stopped
  std::vector<format::Level> levels;
  std::vector<cook::BakeReport> reports;
  std::vector<OpRecord> ops;
  uint64_t raysTraced = 0;
};

// Replays the bake in `dir` with a StepSession. Errors: a missing or refused work file (the
// message names it; exit 2), or the bake's own error.
Result<StepOutcome> replayBake(const std::string& dir, const cook::Scene& scene, const cook::BakeOptions& options,
                               const std::vector<format::Target>& targets, StepMode mode, uint64_t target, int index,
                               int shards);

}  // namespace glim::distribute
