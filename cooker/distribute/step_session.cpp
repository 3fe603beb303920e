#include "cooker/distribute/step_session.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cooker/distribute/content_hash.h"
#include "cooker/distribute/work_file.h"
#include "cooker/plan/bake_plan.h"

namespace glim::distribute {

namespace {

// Bumped when what an operation computes from the same inputs changes.
constexpr uint32_t kOpsVersion = 1;

std::vector<uint8_t> encodeCapture(const cook::CaptureResult& r, uint64_t begin, uint64_t end) {
  ByteWriter w;
  w.pod(begin);
  w.pod(end);
  w.array(r.sh);
  w.array(r.backFaceFraction);
  w.array(r.stoppedEarly);
  w.pod(r.stats.rays);
  w.pod(r.stats.earlyStops);
  w.pod(r.stats.backFaceHits);
  w.pod(r.stats.seconds);
  return std::move(w.bytes);
}

bool decodeCapture(const std::vector<uint8_t>& bytes, cook::CaptureResult& r, uint64_t& begin, uint64_t& end) {
  ByteReader in(bytes);
  in.pod(begin);
  in.pod(end);
  in.array(r.sh);
  in.array(r.backFaceFraction);
  in.array(r.stoppedEarly);
  in.pod(r.stats.rays);
  in.pod(r.stats.earlyStops);
  in.pod(r.stats.backFaceHits);
  in.pod(r.stats.seconds);
  const uint64_t n = end - begin;
  return in.atEnd() && end >= begin && r.sh.size() == n && r.backFaceFraction.size() == n &&
         (r.stoppedEarly.empty() || r.stoppedEarly.size() == n);
}

// `round`: the call's place in its stage. What a capture sees at a hit (its RadianceFn) is
// code, not data: two calls of a stage with the same points and options (the probes' validity
// and lighting captures at one cube resolution) differ by their place.
uint64_t callKey(uint64_t context, int round, const std::vector<cook::CapturePoint>& points,
                 const cook::CaptureOptions& o) {
  Hasher h;
  h.text("capture").pod(kOpsVersion).pod(context).pod(round);
  h.pod(uint64_t(points.size()));
  for (size_t i = 0; i < points.size(); ++i) {
    const cook::CapturePoint& p = points[i];
    // A point with no key of its own is seeded by its index (radiance_capture.h).
    const uint64_t key = p.sampleKey == cook::CapturePoint::kIndexKey ? uint64_t(i) : p.sampleKey;
    h.pod(p.position).pod(p.normal).pod(uint8_t(p.fullSphere)).pod(key);
  }
  h.pod(o.cubeResolution).pod(uint8_t(o.jitter)).pod(uint8_t(o.sampler)).pod(o.hemisphereSamples);
  h.pod(uint8_t(o.occlusionOnly)).pod(uint8_t(o.adaptiveRays)).pod(o.adaptiveTolerance).pod(o.seed).pod(o.normalOffset);
  h.pod(uint8_t(o.cubeFrame));
  return h.digest();
}

// The running program's own bytes: results are reused only by the build that made them, so a
// work directory kept across glimcook builds is recomputed rather than served a changed
// computation's old results. Read once per process.
uint64_t codeIdentity() {
  static const uint64_t identity = [] {
    Hasher h;
    h.text("code");
    std::ifstream in("/proc/self/exe", std::ios::binary);
    std::vector<char> buf(1 << 20);
    while (in) {
      in.read(buf.data(), std::streamsize(buf.size()));
      if (in.gcount() > 0) h.bytes(buf.data(), size_t(in.gcount()));
    }
    return h.digest();
  }();
  return identity;
}

}  // namespace

const char* opKindName(WorkOp::Kind kind) {
  switch (kind) {
    case WorkOp::Kind::Capture: return "capture";
    case WorkOp::Kind::DistanceField: return "distance-field";
    case WorkOp::Kind::Pack: return "pack";
    case WorkOp::Kind::Done: return "done";
  }
  return "?";
}

// The backend the bake's stages see: captures go through the session, shadow rays straight
// to the ray tracer (they are cheap, O(points), and every replay traces them again).
class StepSession::ShardCapture : public cook::RadianceCapture {
 public:
  ShardCapture(StepSession& session, std::unique_ptr<cook::RadianceCapture> backend)
      : session_(session), backend_(std::move(backend)) {}
  cook::CaptureResult capture(const std::vector<cook::CapturePoint>& points, const cook::RadianceFn& radiance,
                              const cook::CaptureOptions& options) const override {
    return session_.capture(*backend_, points, radiance, options);
  }
  std::vector<uint8_t> occluded(const std::vector<cook::ShadowRay>& rays, int threads) const override {
    return backend_->occluded(rays, threads);
  }
  // The metals' environment captures: a few thousand rays a pass, traced on every replay.
  std::vector<glm::vec3> radianceAlong(const std::vector<cook::TraceRay>& rays, const cook::RadianceFn& radiance,
                                       int threads) const override {
    return backend_->radianceAlong(rays, radiance, threads);
  }

 private:
  StepSession& session_;
  std::unique_ptr<cook::RadianceCapture> backend_;
};

StepSession::StepSession(std::string dir, const cook::Scene& scene, const cook::BakeOptions& options, StepMode mode,
                         uint64_t target, int index, int shards)
    : dir_(std::move(dir)), scene_(scene), mode_(mode), target_(target), index_(index), shards_(std::max(1, shards)) {
  geometry_ = geometryKey(scene);
  materials_ = materialsKey(scene);
  lights_ = lightsKey(scene);
  sky_ = skyKey(scene);
  {
    // The resolved settings and the effects decided (the plan's JSON, as the level's meta has it).
    Hasher h;
    h.text("settings");
    auto plan = cook::planBake(scene, options);
    h.text(plan ? plan->json(0) : plan.message());
    settings_ = h.digest();
    // The distance field reads the shadow map's resolution and its mode, nothing else of them.
    Hasher d;
    d.text("shadow settings");
    if (plan) d.pod(plan->settings.shadowMapResolution).pod(uint8_t(plan->settings.staticShadowRays));
    shadowSettings_ = d.digest();
  }
  hooks_.wrapCapture = [this](std::unique_ptr<cook::RadianceCapture> backend, const cook::AtlasLayout& atlas) {
    Hasher h;
    h.text("group").pod(kOpsVersion).pod(codeIdentity()).pod(geometry_);
    h.pod(atlas.pageSize).pod(atlas.pageCount).pod(uint64_t(atlas.entries.size()));
    for (const cook::AtlasEntry& e : atlas.entries)
      h.pod(e.instance).pod(e.page).pod(e.x).pod(e.y).pod(e.width).pod(e.height).pod(e.scale).pod(e.offset).pod(e.texelsPerMeter);
    group_ = h.digest();
    context_ = group_;
    chain_ = group_;
    return std::unique_ptr<cook::RadianceCapture>(std::make_unique<ShardCapture>(*this, std::move(backend)));
  };
  hooks_.stageStarts = [this](const char* stage) { stageStarts(stage); };
  hooks_.radiosityPassStarts = [this](int pass, const std::vector<glm::vec3>& lo, bool sees) { passStarts(pass, lo, sees); };
  hooks_.distanceField = [this](const std::function<Result<cook::ShadowDistanceField>()>& bake) { return distanceField(bake); };
}

std::string StepSession::callPath(uint64_t key) const { return dir_ + "/calls/" + hexKey(key) + ".gwk"; }

std::string StepSession::partPath(uint64_t key, int index, int shards) const {
  return dir_ + "/calls/" + hexKey(key) + ".part-" + std::to_string(index) + "-of-" + std::to_string(shards) + ".gwk";
}

std::string StepSession::distanceFieldPath(uint64_t key) const { return dir_ + "/df/" + hexKey(key) + ".gwk"; }

WorkOp StepSession::nextOp(WorkOp::Kind kind, uint64_t key, std::string label, uint64_t points) {
  WorkOp op;
  op.kind = kind;
  op.ordinal = ordinal_++;
  op.key = key;
  op.label = std::move(label);
  op.points = points;
  return op;
}

void StepSession::unserved(const WorkOp& op, const std::string& path) {
  if (mode_ == StepMode::Advance || (mode_ == StepMode::Merge && op.ordinal > target_)) throw StepBoundary{op, false};
  if (mode_ == StepMode::Run && op.ordinal > target_) throw StepBoundary{op, true};  // the target was merged already
  throw StepFailure{path + ": missing: operation " + std::to_string(op.ordinal) + " (" + op.label +
                    ") was not merged before operation " + std::to_string(target_) + "; run the protocol in order"};
}

void StepSession::stageStarts(const char* stage) {
  const std::string s = stage;
  round_ = 0;
  if (s == "texels") {
    Hasher h;
    h.text("texels").pod(group_);
    context_ = h.digest();
    label_ = "texels: back faces";
  } else if (s == "radiosity") {
    label_ = "radiosity";
  } else if (s == "probes") {
    // What the probes see is the final lighting: everything the lightmap bake read, which the
    // chain of its capture keys and the scene's keys determine.
    Hasher h;
    h.text("probes").pod(group_).pod(chain_).pod(materials_).pod(lights_).pod(sky_).pod(settings_);
    context_ = h.digest();
    label_ = "probes";
  } else if (s == "pack") {
    Hasher h;
    h.text("pack").pod(kOpsVersion).pod(ordinal_).pod(chain_).pod(materials_).pod(lights_).pod(sky_).pod(settings_);
    const WorkOp op = nextOp(WorkOp::Kind::Pack, h.digest(), "pack", 0);
    if (mode_ == StepMode::Run && op.ordinal == target_) {
      ops_.push_back({op, false});
      return;  // the caller writes the levels
    }
    if (mode_ == StepMode::Merge && op.ordinal == target_) throw StepBoundary{WorkOp{}, true};
    unserved(op, dir_);
  }
}

void StepSession::passStarts(int pass, const std::vector<glm::vec3>& lo, bool seesEmitters) {
  // A pass's captures see the sky and the shape lights when it sees emitters, and every bake
  // point's outgoing radiance at hits: nothing else beyond the geometry (in group_).
  Hasher h;
  h.text("pass").pod(group_).pod(uint8_t(seesEmitters));
  if (seesEmitters) {
    h.pod(sky_);
    for (const cook::ShapeLight& l : scene_.shapeLights) h.pod(l.radiance);
  }
  h.array(lo);
  context_ = h.digest();
  label_ = "pass " + std::to_string(pass);
  round_ = 0;
}

cook::CaptureResult StepSession::capture(const cook::RadianceCapture& backend,
                                         const std::vector<cook::CapturePoint>& points, const cook::RadianceFn& radiance,
                                         const cook::CaptureOptions& options) {
  const uint64_t key = callKey(context_, round_, points, options);
  {
    Hasher h;
    h.pod(chain_).pod(key);
    chain_ = h.digest();
  }
  std::string label = label_;
  if (label_.rfind("pass ", 0) == 0) label += " round " + std::to_string(round_);
  else if (label_ == "probes") label += round_ == 0 ? ": validity" : round_ == 1 ? ": lighting" : ": capture " + std::to_string(round_);
  ++round_;
  const WorkOp op = nextOp(WorkOp::Kind::Capture, key, label, points.size());
  const std::string path = callPath(key);

  cook::CaptureResult merged;
  if (std::filesystem::exists(path)) {
    auto bytes = readWorkFile(path, WorkKind::Capture, key);
    uint64_t begin = 0, end = 0;
    if (bytes && decodeCapture(*bytes, merged, begin, end) && begin == 0 && end == points.size()) {
      ops_.push_back({op, true, merged.stats.rays});
      return merged;
    }
    // A bad merged file is made again, as if it were not there.
  }
  if (!(op.ordinal == target_ && mode_ != StepMode::Advance)) unserved(op, path);

  if (mode_ == StepMode::Run) {
    // This shard's contiguous range of the call's points. Every point of a call traces the same
    // rays (one kind of point, one sampler), so equal counts are equal estimated costs; the
    // ranges of a radiosity round cover the texels that interpolation left to capture.
    const uint64_t n = points.size();
    const uint64_t begin = n * uint64_t(index_) / uint64_t(shards_), end = n * uint64_t(index_ + 1) / uint64_t(shards_);
    std::vector<cook::CapturePoint> slice(points.begin() + long(begin), points.begin() + long(end));
    for (size_t i = 0; i < slice.size(); ++i)
      if (slice[i].sampleKey == cook::CapturePoint::kIndexKey) slice[i].sampleKey = begin + i;
    std::fprintf(stderr, "shard %d of %d, step %llu (%s): capturing points [%llu, %llu) of %llu\n", index_, shards_,
                 static_cast<unsigned long long>(op.ordinal), op.label.c_str(), static_cast<unsigned long long>(begin),
                 static_cast<unsigned long long>(end), static_cast<unsigned long long>(n));
    cook::CaptureResult part = backend.capture(slice, radiance, options);
    raysTraced_ += part.stats.rays;
    if (part.stoppedEarly.size() != part.sh.size()) part.stoppedEarly.assign(part.sh.size(), 0);
    Hasher h;
    h.pod(key).pod(index_).pod(shards_);
    std::error_code ec;
    std::filesystem::create_directories(dir_ + "/calls", ec);
    if (Status st = writeWorkFile(partPath(key, index_, shards_), WorkKind::Part, h.digest(), encodeCapture(part, begin, end));
        !st)
      throw StepFailure{st.message()};
    ops_.push_back({op, false, part.stats.rays});
    throw StepBoundary{op, true};
  }

  // Merge: every shard's part, in order, each checked.
  merged = cook::CaptureResult{};
  uint64_t at = 0;
  for (int i = 0; i < shards_; ++i) {
    const std::string pp = partPath(key, i, shards_);
    Hasher h;
    h.pod(key).pod(i).pod(shards_);
    auto bytes = readWorkFile(pp, WorkKind::Part, h.digest());
    if (!bytes) throw StepFailure{bytes.message() + " (shard " + std::to_string(i) + " of " + std::to_string(shards_) +
                                  ", operation " + std::to_string(op.ordinal) + ": " + op.label + ")"};
    cook::CaptureResult part;
    uint64_t begin = 0, end = 0;
    const uint64_t n = points.size();
    if (!decodeCapture(*bytes, part, begin, end) || begin != at || begin != n * uint64_t(i) / uint64_t(shards_) ||
        end != n * uint64_t(i + 1) / uint64_t(shards_))
      throw StepFailure{pp + ": payload does not hold points [" + std::to_string(n * uint64_t(i) / uint64_t(shards_)) + ", " +
                        std::to_string(n * uint64_t(i + 1) / uint64_t(shards_)) + ") of the call"};
    merged.sh.insert(merged.sh.end(), part.sh.begin(), part.sh.end());
    merged.backFaceFraction.insert(merged.backFaceFraction.end(), part.backFaceFraction.begin(), part.backFaceFraction.end());
    merged.stoppedEarly.insert(merged.stoppedEarly.end(), part.stoppedEarly.begin(), part.stoppedEarly.end());
    merged.stats.rays += part.stats.rays;
    merged.stats.earlyStops += part.stats.earlyStops;
    merged.stats.backFaceHits += part.stats.backFaceHits;
    merged.stats.seconds += part.stats.seconds;
    at = end;
  }
  if (Status st = writeWorkFile(path, WorkKind::Capture, key, encodeCapture(merged, 0, points.size())); !st)
    throw StepFailure{st.message()};
  for (int i = 0; i < shards_; ++i) {
    std::error_code ec;
    std::filesystem::remove(partPath(key, i, shards_), ec);  // the merged file holds them now
  }
  ops_.push_back({op, false, merged.stats.rays});
  return merged;
}

Result<cook::ShadowDistanceField> StepSession::distanceField(
    const std::function<Result<cook::ShadowDistanceField>()>& bake) {
  Hasher h;
  h.text("distance-field").pod(kOpsVersion).pod(group_).pod(shadowSettings_);
  if (const cook::PunctualLight* sun = scene_.sun()) h.pod(sun->direction).pod(sun->color).pod(sun->intensity);
  const uint64_t key = h.digest();
  const WorkOp op = nextOp(WorkOp::Kind::DistanceField, key, "distance field", 0);
  const std::string path = distanceFieldPath(key);
  auto decode = [&](const std::vector<uint8_t>& bytes, cook::ShadowDistanceField& df) {
    ByteReader in(bytes);
    uint64_t pages = 0;
    in.pod(df.pageSize);
    in.pod(pages);
    if (!in.ok() || pages > 4096) return false;
    df.pages.resize(size_t(pages));
    for (auto& p : df.pages) in.array(p);
    in.pod(df.stats);
    return in.atEnd();
  };
  if (std::filesystem::exists(path)) {
    auto bytes = readWorkFile(path, WorkKind::DistanceField, key);
    cook::ShadowDistanceField df;
    if (bytes && decode(*bytes, df)) {
      ops_.push_back({op, true});
      return df;
    }
    if (mode_ == StepMode::Merge && op.ordinal == target_)
      throw StepFailure{bytes ? path + ": payload does not decode" : bytes.message()};
  }
  if (!(op.ordinal == target_ && mode_ != StepMode::Advance)) unserved(op, path);
  if (mode_ == StepMode::Merge)
    throw StepFailure{path + ": missing: the distance-field step (operation " + std::to_string(op.ordinal) +
                      ") has not run"};
  if (index_ != 0) throw StepBoundary{op, true};  // one process bakes it
  auto df = bake();
  if (!df) throw StepFailure{df.message()};
  ByteWriter w;
  w.pod(df->pageSize);
  w.pod(uint64_t(df->pages.size()));
  for (const auto& p : df->pages) w.array(p);
  w.pod(df->stats);
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/df", ec);
  if (Status st = writeWorkFile(path, WorkKind::DistanceField, key, w.bytes); !st) throw StepFailure{st.message()};
  ops_.push_back({op, false});
  throw StepBoundary{op, true};
}

}  // namespace glim::distribute
