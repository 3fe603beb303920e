#include "cooker/distribute/work_dir.h"

#include <filesystem>

#include "cooker/distribute/content_hash.h"
#include "cooker/distribute/work_file.h"

namespace glim::distribute {

namespace {

constexpr uint64_t kManifestKey = 0x4d414e4946455354ull;  // manifests are not keyed by inputs
constexpr uint64_t kStateKey = 0x5354415445000000ull;

}  // namespace

uint64_t Manifest::key() const {
  Hasher h;
  h.text("manifest").text(scene).pod(uint64_t(outputs.size()));
  for (const auto& o : outputs) h.text(o);
  h.pod(uint64_t(args.size()));
  for (const auto& a : args) h.text(a);
  h.pod(shards);
  return h.digest();
}

Status writeManifest(const std::string& dir, const Manifest& m) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create the work directory: " + ec.message());
  ByteWriter w;
  w.text(m.scene);
  w.pod(uint64_t(m.outputs.size()));
  for (const auto& o : m.outputs) w.text(o);
  w.pod(uint64_t(m.args.size()));
  for (const auto& a : m.args) w.text(a);
  w.pod(m.shards);
  return writeWorkFile(dir + "/manifest.gwk", WorkKind::Manifest, kManifestKey, w.bytes);
}

Result<Manifest> readManifest(const std::string& dir) {
  const std::string path = dir + "/manifest.gwk";
  auto bytes = readWorkFile(path, WorkKind::Manifest, kManifestKey);
  if (!bytes) return bytes.error();
  ByteReader in(*bytes);
  Manifest m;
  uint64_t n = 0;
  in.text(m.scene);
  in.pod(n);
  for (uint64_t i = 0; in.ok() && i < n; ++i) in.text(m.outputs.emplace_back());
  in.pod(n);
  for (uint64_t i = 0; in.ok() && i < n; ++i) in.text(m.args.emplace_back());
  in.pod(m.shards);
  if (!in.atEnd() || m.shards < 1) return makeError(path + ": payload does not decode as a manifest");
  return m;
}

Status writeState(const std::string& dir, const StepState& s) {
  ByteWriter w;
  w.pod(uint8_t(s.op.kind));
  w.pod(s.op.ordinal);
  w.pod(s.op.key);
  w.text(s.op.label);
  w.pod(s.op.points);
  w.pod(s.width);
  w.pod(s.manifest);
  return writeWorkFile(dir + "/state.gwk", WorkKind::State, kStateKey, w.bytes);
}

Result<StepState> readState(const std::string& dir) {
  const std::string path = dir + "/state.gwk";
  auto bytes = readWorkFile(path, WorkKind::State, kStateKey);
  if (!bytes) return bytes.error();
  ByteReader in(*bytes);
  StepState s;
  uint8_t kind = 0;
  in.pod(kind);
  in.pod(s.op.ordinal);
  in.pod(s.op.key);
  in.text(s.op.label);
  in.pod(s.op.points);
  in.pod(s.width);
  in.pod(s.manifest);
  if (!in.atEnd() || kind > uint8_t(WorkOp::Kind::Done) || s.width < 1)
    return makeError(path + ": payload does not decode as a state");
  s.op.kind = WorkOp::Kind(kind);
  return s;
}

std::string describeStep(const StepState& s) {
  if (s.op.kind == WorkOp::Kind::Done) return "done";
  return std::to_string(s.op.ordinal) + " " + std::to_string(s.width) + " " + s.op.label;
}

Result<StepOutcome> replayBake(const std::string& dir, const cook::Scene& scene, const cook::BakeOptions& options,
                               const std::vector<format::Target>& targets, StepMode mode, uint64_t target, int index,
                               int shards) {
  StepSession session(dir, scene, options, mode, target, index, shards);
  StepOutcome out;
  try {
    auto levels = cook::bakeLevels(scene, options, targets, out.reports, nullptr, &session.hooks());
    if (!levels) return levels.error();
    out.levels = std::move(*levels);
    out.completed = true;
  } catch (const StepBoundary& b) {
    out.boundary = b;
  } catch (const StepFailure& f) {
    return makeError(f.message);
  }
  out.ops = session.ops();
  out.raysTraced = session.raysTraced();
  return out;
}

}  // namespace glim::distribute
