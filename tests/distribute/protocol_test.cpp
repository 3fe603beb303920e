// The distributed bake's protocol in one process (cooker/distribute/step_session.h): every
// step replayed with its own StepSession as separate processes would, shards and merges in
// order; the levels against the single-process bake, byte for byte; merges that refuse a
// missing, corrupted, truncated or foreign part; and a re-bake that redoes only what changed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "tests/support/scene_builders.h"
#include "cooker/bake/bake_level.h"
#include "cooker/distribute/work_dir.h"
#include "cooker/distribute/work_file.h"
#include "cooker/pack/encode_level.h"

namespace {

using namespace glim;
using namespace glim::cook;
using distribute::StepMode;
using distribute::WorkOp;
namespace fs = std::filesystem;

// Emitters (a lamp box, the sky), a sun, and enough passes that each sees the last.
Scene emitterScene() {
  Scene s;
  int grey = test::addMaterial(s, glm::vec3(0.6f));
  int red = test::addMaterial(s, glm::vec3(0.7f, 0.2f, 0.2f));
  int lamp = test::addMaterial(s, glm::vec3(0.6f), glm::vec3(4.0f, 3.0f, 2.0f));
  test::addGround(s, 6.0f, grey);
  test::addBox(s, {-1, 0, -1}, {1, 2, 1}, false, red);
  test::addBox(s, {2, 0, 2}, {2.5f, 0.5f, 2.5f}, false, lamp);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(0.5f, 0.6f, 0.8f);
  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
  Instance dyn;  // a dynamic object: the probes are baked for it
  dyn.mesh = 1;
  dyn.dynamic = true;
  dyn.transform[3] = glm::vec4(4, 0, 4, 1);
  s.instances.push_back(dyn);
  return s;
}

BakeOptions options() {
  BakeOptions o;
  o.quality = BakeQuality::Draft;  // interpolation, later-pass rays, the bounce tail
  o.cubeResolution = 8;
  o.bounces = 3;
  o.texelsPerMeter = 3.0f;
  o.shadowMapResolution = 512;
  o.pack.environmentSize = 16;
  o.pack.environmentSamples = 64;
  o.threads = 2;
  return o;
}

std::vector<uint8_t> bytesOf(const format::Level& level) {
  auto b = pack::encodeLevel(level);
  EXPECT_TRUE(b.ok()) << b.message();
  return b ? *b : std::vector<uint8_t>{};
}

struct TempDir {
  TempDir() {
    char tmpl[] = "/tmp/glim-protocol-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};

// What a whole protocol bake did: the levels, and per operation label whether this bake
// computed it (true) or took it from the directory.
struct ProtocolBake {
  std::vector<std::vector<uint8_t>> levels;
  std::map<std::string, bool> computed;
  size_t steps = 0;
  uint64_t rays = 0;
};

ProtocolBake runProtocol(const std::string& dir, const Scene& scene, const BakeOptions& o,
                         const std::vector<format::Target>& targets, int shards) {
  ProtocolBake out;
  auto state = distribute::replayBake(dir, scene, o, targets, StepMode::Advance, 0, 0, 1);
  EXPECT_TRUE(state.ok()) << state.message();
  if (!state) return out;
  WorkOp op = state->boundary.op;
  std::vector<distribute::OpRecord> ops;
  for (int guard = 0; guard < 200 && op.kind != WorkOp::Kind::Done; ++guard) {
    const int width = op.kind == WorkOp::Kind::Capture ? shards : 1;
    ++out.steps;
    for (int i = width - 1; i >= 0; --i) {  // any order: each shard writes its own part
      auto run = distribute::replayBake(dir, scene, o, targets, StepMode::Run, op.ordinal, i, width);
      EXPECT_TRUE(run.ok()) << run.message();
      if (!run) return out;
      out.rays += run->raysTraced;
      if (run->completed) {
        out.levels.clear();
        for (const format::Level& l : run->levels) out.levels.push_back(bytesOf(l));
      } else {
        EXPECT_TRUE(run->boundary.done) << op.label;
      }
    }
    auto merged = distribute::replayBake(dir, scene, o, targets, StepMode::Merge, op.ordinal, 0, width);
    EXPECT_TRUE(merged.ok()) << merged.message();
    if (!merged) return out;
    if (op.kind != WorkOp::Kind::Pack) ops = merged->ops;
    out.computed[op.label] = true;
    op = merged->boundary.op;
  }
  for (const auto& rec : ops)
    if (!out.computed.count(rec.op.label)) out.computed[rec.op.label] = false;
  return out;
}

std::vector<std::vector<uint8_t>> unsharded(const Scene& scene, const BakeOptions& o,
                                            const std::vector<format::Target>& targets) {
  std::vector<BakeReport> reports;
  auto levels = bakeLevels(scene, o, targets, reports);
  EXPECT_TRUE(levels.ok()) << levels.message();
  std::vector<std::vector<uint8_t>> out;
  if (levels)
    for (const format::Level& l : *levels) out.push_back(bytesOf(l));
  return out;
}

bool anyComputed(const ProtocolBake& b, const std::string& prefix) {
  for (const auto& [label, computed] : b.computed)
    if (label.rfind(prefix, 0) == 0 && computed) return true;
  return false;
}

bool anyTaken(const ProtocolBake& b, const std::string& prefix) {
  for (const auto& [label, computed] : b.computed)
    if (label.rfind(prefix, 0) == 0 && !computed) return true;
  return false;
}

TEST(Protocol, OneAndThreeShardsGiveTheSingleProcessBytes) {
  const Scene scene = emitterScene();
  const BakeOptions o = options();
  const std::vector<format::Target> targets = {format::Target::Pc};
  const auto reference = unsharded(scene, o, targets);
  ASSERT_EQ(reference.size(), 1u);
  for (int shards : {1, 3}) {
    TempDir dir;
    ProtocolBake b = runProtocol(dir.path, scene, o, targets, shards);
    ASSERT_EQ(b.levels.size(), 1u) << shards << " shards";
    EXPECT_TRUE(b.levels[0] == reference[0]) << shards << " shards: the level differs from the single-process bake";
    EXPECT_TRUE(anyComputed(b, "pass 4")) << "bounces 3: passes 1 to 4";
    EXPECT_TRUE(anyComputed(b, "pass 1 round 2")) << "interpolation: the coarse grid, then two levels";
    EXPECT_TRUE(anyComputed(b, "distance field"));
    EXPECT_TRUE(anyComputed(b, "probes: lighting"));
    EXPECT_GT(b.rays, 0u);
  }
}

TEST(Protocol, SeveralTargetsShareTheWorkAndMatch) {
  const Scene scene = emitterScene();
  BakeOptions o = options();
  o.bounces = 1;
  const std::vector<format::Target> targets = {format::Target::Ios, format::Target::Pc};
  const auto reference = unsharded(scene, o, targets);
  TempDir dir;
  ProtocolBake b = runProtocol(dir.path, scene, o, targets, 2);
  ASSERT_EQ(b.levels.size(), 2u);
  EXPECT_TRUE(b.levels == reference);
}

// Runs the protocol to its first radiosity capture step and returns that op.
WorkOp firstPassStep(const std::string& dir, const Scene& scene, const BakeOptions& o,
                     const std::vector<format::Target>& targets, int shards) {
  WorkOp op;
  auto state = distribute::replayBake(dir, scene, o, targets, StepMode::Advance, 0, 0, 1);
  if (!state) return op;
  op = state->boundary.op;
  while (op.kind != WorkOp::Kind::Done && op.label.rfind("pass ", 0) != 0) {
    for (int i = 0; i < shards; ++i)
      (void)distribute::replayBake(dir, scene, o, targets, StepMode::Run, op.ordinal, i, shards);
    auto merged = distribute::replayBake(dir, scene, o, targets, StepMode::Merge, op.ordinal, 0, shards);
    if (!merged) return WorkOp{};
    op = merged->boundary.op;
  }
  return op;
}

TEST(Protocol, MergeRefusesAMissingCorruptedTruncatedOrForeignPartNamingIt) {
  const Scene scene = emitterScene();
  const BakeOptions o = options();
  const std::vector<format::Target> targets = {format::Target::Pc};
  TempDir dir;
  const WorkOp op = firstPassStep(dir.path, scene, o, targets, 3);
  ASSERT_EQ(op.kind, WorkOp::Kind::Capture) << op.label;
  for (int i : {0, 2}) ASSERT_TRUE(distribute::replayBake(dir.path, scene, o, targets, StepMode::Run, op.ordinal, i, 3).ok());
  distribute::StepSession names(dir.path, scene, o, StepMode::Merge, op.ordinal, 0, 3);
  const std::string part1 = names.partPath(op.key, 1, 3);
  auto merge = [&] { return distribute::replayBake(dir.path, scene, o, targets, StepMode::Merge, op.ordinal, 0, 3); };

  auto missing = merge();
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find(part1 + ": missing"), std::string::npos) << missing.message();

  ASSERT_TRUE(distribute::replayBake(dir.path, scene, o, targets, StepMode::Run, op.ordinal, 1, 3).ok());
  std::vector<uint8_t> good;
  {
    std::ifstream in(part1, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(good.size(), 100u);
  auto write = [&](const std::vector<uint8_t>& bytes) {
    std::ofstream f(part1, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  };
  std::vector<uint8_t> flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  write(flipped);
  auto corrupt = merge();
  ASSERT_FALSE(corrupt.ok());
  EXPECT_NE(corrupt.message().find(part1 + ": payload checksum mismatch"), std::string::npos) << corrupt.message();

  write(std::vector<uint8_t>(good.begin(), good.begin() + long(good.size() / 2)));
  auto truncated = merge();
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.message().find(part1 + ": truncated"), std::string::npos) << truncated.message();

  // Shard 0's part where shard 1's belongs: made for other inputs.
  {
    std::ifstream in(names.partPath(op.key, 0, 3), std::ios::binary);
    write(std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  auto foreign = merge();
  ASSERT_FALSE(foreign.ok());
  EXPECT_NE(foreign.message().find(part1 + ": made from other inputs"), std::string::npos) << foreign.message();

  write(good);
  auto ok = merge();
  ASSERT_TRUE(ok.ok()) << ok.message();
  EXPECT_GT(ok->boundary.op.ordinal, op.ordinal);
}

TEST(Protocol, ARebakeRedoesOnlyWhatChanged) {
  Scene scene = emitterScene();
  const BakeOptions o = options();
  const std::vector<format::Target> targets = {format::Target::Pc};
  TempDir dir;
  ProtocolBake first = runProtocol(dir.path, scene, o, targets, 2);
  ASSERT_EQ(first.levels.size(), 1u);

  // Nothing changed: only the pack step runs, no ray is traced, the bytes are the same.
  ProtocolBake again = runProtocol(dir.path, scene, o, targets, 2);
  EXPECT_EQ(again.steps, 1u) << "only the pack step";
  EXPECT_EQ(again.rays, 0u);
  EXPECT_FALSE(anyComputed(again, "texels") || anyComputed(again, "pass") || anyComputed(again, "distance field") ||
               anyComputed(again, "probes"));
  ASSERT_EQ(again.levels.size(), 1u);
  EXPECT_TRUE(again.levels[0] == first.levels[0]);

  // The sun moved: the passes it lights and the distance field run again; the texels, and
  // pass 1 (sky and emitters only), do not.
  scene.lights[0].direction = glm::normalize(glm::vec3(-0.5f, -1.0f, 0.2f));
  ProtocolBake sun = runProtocol(dir.path, scene, o, targets, 2);
  EXPECT_TRUE(anyTaken(sun, "texels") && !anyComputed(sun, "texels"));
  EXPECT_TRUE(anyTaken(sun, "pass 1") && !anyComputed(sun, "pass 1"));
  EXPECT_TRUE(anyComputed(sun, "pass 2") && anyComputed(sun, "pass 4"));
  EXPECT_TRUE(anyComputed(sun, "distance field"));
  EXPECT_TRUE(anyComputed(sun, "probes"));
  ASSERT_EQ(sun.levels.size(), 1u);
  EXPECT_TRUE(sun.levels == unsharded(scene, o, targets));

  // One material's colour: the bounces it reflects run again; the texels, pass 1 and the
  // distance field do not.
  scene.materials[1].baseColorFactor = glm::vec4(0.2f, 0.7f, 0.2f, 1.0f);
  ProtocolBake colour = runProtocol(dir.path, scene, o, targets, 2);
  EXPECT_FALSE(anyComputed(colour, "texels") || anyComputed(colour, "pass 1") || anyComputed(colour, "distance field"));
  EXPECT_TRUE(anyComputed(colour, "pass 2"));
  ASSERT_EQ(colour.levels.size(), 1u);
  EXPECT_TRUE(colour.levels == unsharded(scene, o, targets));
}

TEST(WorkFile, RefusesWhatIsNotWholeAndOurs) {
  TempDir dir;
  const std::string path = dir.path + "/x.gwk";
  const std::vector<uint8_t> payload = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  ASSERT_TRUE(distribute::writeWorkFile(path, distribute::WorkKind::Capture, 42, payload).ok());
  auto back = distribute::readWorkFile(path, distribute::WorkKind::Capture, 42);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(*back, payload);
  auto kind = distribute::readWorkFile(path, distribute::WorkKind::Part, 42);
  ASSERT_FALSE(kind.ok());
  EXPECT_NE(kind.message().find("a CAPT file where a PART file belongs"), std::string::npos) << kind.message();
  auto key = distribute::readWorkFile(path, distribute::WorkKind::Capture, 43);
  ASSERT_FALSE(key.ok());
  EXPECT_NE(key.message().find("made from other inputs"), std::string::npos) << key.message();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << "{\"not\": \"a work file at all, but long enough to have a header\"}";
  }
  auto foreign = distribute::readWorkFile(path, distribute::WorkKind::Capture, 42);
  ASSERT_FALSE(foreign.ok());
  EXPECT_NE(foreign.message().find(path + ": not a glim work file"), std::string::npos) << foreign.message();
  auto missing = distribute::readWorkFile(dir.path + "/none.gwk", distribute::WorkKind::Capture, 42);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("none.gwk: missing"), std::string::npos) << missing.message();
}

}  // namespace
