// One process's part in a distributed bake (docs/distributed.md "The protocol"). Every
// process of the protocol runs the whole single-process bake (bakeLevels) from the start with
// the hooks of a StepSession. The bake is deterministic, so each process meets the same
// sequence of operations — capture calls (the texels' back-face test, each radiosity pass's
// capture rounds, the probes' two captures), the distance field, and packing — each keyed by
// a hash of its inputs. An operation whose merged work file is in the directory is served from
// it without tracing a ray; the first one that is not ends the replay (Advance), is computed
// for one shard's range of its points (Run), or is assembled from its shards' parts (Merge).
// The levels are therefore the single-process bake's bytes by construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cooker/bake/bake_hooks.h"
#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"

namespace glim::distribute {

// An operation of the bake that a step does.
struct WorkOp {
  enum class Kind : uint8_t { Capture, DistanceField, Pack, Done };
  Kind kind = Kind::Done;
  uint64_t ordinal = 0;  // its place in the bake's sequence of operations
  uint64_t key = 0;      // hash of its inputs (content_hash.h and the capture's own)
  std::string label;     // "texels: back faces", "pass 2 round 1", "distance field", "probes: lighting", "pack"
  uint64_t points = 0;   // Capture: points in the call
};
const char* opKindName(WorkOp::Kind kind);  // "capture", "distance-field", "pack", "done"

enum class StepMode : uint8_t {
  Advance,  // replay until the first operation that needs work; compute nothing
  Run,      // compute shard `index` of `shards` of operation `target`, then stop
  Merge,    // assemble operation `target` from its parts, replay on to the next that needs work
};

// Thrown by the hooks to end a replay at `op`. Run: `done` once its part is written (or the
// target was found merged already).
struct StepBoundary {
  WorkOp op;
  bool done = false;
};

// A work file that the step needs is missing or refused; the message names it.
struct StepFailure {
  std::string message;
};

struct OpRecord {
  WorkOp op;
  bool served = false;  // taken from the work directory (else computed or assembled by this process)
  uint64_t rays = 0;    // Capture: the call's rays (all shards')
};

class StepSession {
 public:
  // `dir`: the work directory. Run and Merge: the operation `target` and its shard count;
  // Run: this process's shard `index`.
  StepSession(std::string dir, const cook::Scene& scene, const cook::BakeOptions& options, StepMode mode,
              uint64_t target, int index, int shards);

  const cook::BakeHooks& hooks() const { return hooks_; }
  const std::vector<OpRecord>& ops() const { return ops_; }
  uint64_t raysTraced() const { return raysTraced_; }  // by this process's captures

  std::string callPath(uint64_t key) const;
  std::string partPath(uint64_t key, int index, int shards) const;
  std::string distanceFieldPath(uint64_t key) const;

 private:
  class ShardCapture;
  friend class ShardCapture;

  cook::CaptureResult capture(const cook::RadianceCapture& backend, const std::vector<cook::CapturePoint>& points,
                              const cook::RadianceFn& radiance, const cook::CaptureOptions& options);
  Result<cook::ShadowDistanceField> distanceField(const std::function<Result<cook::ShadowDistanceField>()>& bake);
  void stageStarts(const char* stage);
  void passStarts(int pass, const std::vector<glm::vec3>& lo, bool seesEmitters);
  WorkOp nextOp(WorkOp::Kind kind, uint64_t key, std::string label, uint64_t points);
  // The replay reached `op` and nothing serves it: end here, or fail if it should have been merged.
  [[noreturn]] void unserved(const WorkOp& op, const std::string& path);

  std::string dir_;
  const cook::Scene& scene_;
  StepMode mode_;
  uint64_t target_;
  int index_, shards_;
  cook::BakeHooks hooks_;
  std::vector<OpRecord> ops_;
  uint64_t raysTraced_ = 0;
  uint64_t ordinal_ = 0;
  // Keys of the inputs.
  uint64_t geometry_ = 0, materials_ = 0, lights_ = 0, sky_ = 0, settings_ = 0, shadowSettings_ = 0;
  uint64_t group_ = 0;         // the lighting bake in progress: geometry + atlas
  uint64_t context_ = 0;       // what the current stage's captures see beyond their points and options
  uint64_t chain_ = 0;         // every capture key of the lighting bake so far, in order
  std::string label_;
  int round_ = 0;
};

}  // namespace glim::distribute
