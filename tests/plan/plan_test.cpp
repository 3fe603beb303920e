// The bake plan (cooker/plan): every effect decided from the scene with a reason, skipped
// work provably zero and its section absent, forced effects equal to a scene that needs
// them, the option table's parser/validation/help, and one bake packed for every target.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <libxml/parser.h>

#include "tests/support/fast_bake.h"
#include "tests/support/scene_builders.h"
#include "cooker/bake/bake_level.h"
#include "cooker/bake/estimate.h"
#include "cooker/bake/sweep.h"
#include "cooker/pack/encode_level.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/option_table.h"
#include "tests/support/run_tool.h"

using glim::test::runCommand;
using glim::test::readFile;

namespace {

using namespace glim;
using namespace glim::cook;

// A lightmapped ground and box; what else is in it is up to each test.
Scene baseScene() {
  Scene s;
  int grey = test::addMaterial(s, glm::vec3(0.6f));
  test::addGround(s, 3.0f, grey);
  test::addBox(s, {-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}, false, grey);
  return s;
}

void addSun(Scene& s) {
  PunctualLight sun;
  sun.name = "sun";
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
}

void addSky(Scene& s) {
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(0.5f, 0.6f, 0.8f);
}

void addDynamic(Scene& s, glm::vec3 at) {
  Instance dyn;
  dyn.name = "dynamic";
  dyn.mesh = 1;
  dyn.dynamic = true;
  dyn.transform[3] = glm::vec4(at, 1);
  s.instances.push_back(dyn);
}

struct Baked {
  format::Level level;
  BakeReport report;
  std::vector<uint8_t> bytes;
};

Baked bake(const Scene& s, const BakeOptions& o) {
  Baked b;
  auto level = bakeLevel(s, o, b.report);
  EXPECT_TRUE(level.ok()) << level.message();
  if (!level) return b;
  b.level = std::move(*level);
  auto bytes = pack::encodeLevel(b.level);
  EXPECT_TRUE(bytes.ok()) << bytes.message();
  if (bytes) b.bytes = std::move(*bytes);
  return b;
}

std::string metaValue(const format::Level& l, const std::string& key) {
  for (const auto& [k, v] : l.meta.entries)
    if (k == key) return v;
  return "";
}

TEST(Plan, ASceneWithoutEmittersSkipsTheEmissivePass) {
  Scene s = baseScene();
  addSun(s);
  auto plan = planBake(s, glim::test::fastBakeOptions());
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_FALSE(plan->on(Effect::EmissivePass));
  EXPECT_NE((*plan)[Effect::EmissivePass].reason.find("nothing emits"), std::string::npos);
  EXPECT_TRUE(plan->on(Effect::DirectLight));
  Baked b = bake(s, glim::test::fastBakeOptions());
  EXPECT_EQ(b.report.work.emissiveRays, 0u);
  EXPECT_GT(b.report.work.bounceRays, 0u) << "the sun's bounce still runs";
  for (const PassReport& p : b.report.passes) EXPECT_NE(p.pass, 1);
  // With a sky it runs.
  addSky(s);
  Baked lit = bake(s, glim::test::fastBakeOptions());
  EXPECT_GT(lit.report.work.emissiveRays, 0u);
}

TEST(Plan, WithoutADirectionalLightNoDistanceFieldAndNoShadowMap) {
  Scene s = baseScene();
  addSky(s);
  addDynamic(s, {2, 0, 2});
  auto plan = planBake(s, glim::test::fastBakeOptions());
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(plan->on(Effect::StaticShadow));
  EXPECT_NE((*plan)[Effect::StaticShadow].reason.find("no directional light"), std::string::npos);
  EXPECT_FALSE(plan->on(Effect::DynamicShadow));
  Baked b = bake(s, glim::test::fastBakeOptions());
  EXPECT_EQ(b.report.work.shadowMapTexels, 0u);
  EXPECT_EQ(b.report.work.distanceFieldTexels, 0u);
  EXPECT_FALSE(b.level.hasStaticShadow) << "no SSHD section";
  EXPECT_FALSE(b.level.meta.bakedEffects & format::kBakedStaticShadow);
  addSun(s);
  Baked sun = bake(s, glim::test::fastBakeOptions());
  EXPECT_GT(sun.report.work.shadowMapTexels, 0u);
  EXPECT_GT(sun.report.work.distanceFieldTexels, 0u);
  EXPECT_TRUE(sun.level.meta.bakedEffects & format::kBakedStaticShadow);
}

TEST(Plan, WithoutDynamicOrProbeLitContentNoProbes) {
  Scene s = baseScene();
  addSky(s);
  auto plan = planBake(s, glim::test::fastBakeOptions());
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(plan->on(Effect::Probes));
  EXPECT_NE((*plan)[Effect::Probes].reason.find("no dynamic or probe-lit"), std::string::npos);
  Baked b = bake(s, glim::test::fastBakeOptions());
  EXPECT_EQ(b.report.work.probes, 0u);
  EXPECT_EQ(b.report.work.probeRays, 0u);
  EXPECT_TRUE(b.level.probeGrids.empty());
  EXPECT_NE(metaValue(b.level, "probes").find("not baked"), std::string::npos);
}

TEST(Plan, WithoutSkinNoSkinSectionAndWithSkinOne) {
  Scene s = baseScene();
  addSky(s);
  Baked plain = bake(s, glim::test::fastBakeOptions());
  EXPECT_TRUE(plain.level.skins.empty());
  EXPECT_EQ(plain.report.work.skinRecords, 0u);
  EXPECT_FALSE(plain.report.plan.on(Effect::Skin));
  s.materials[0].skin = SkinParams{};
  Baked skin = bake(s, glim::test::fastBakeOptions());
  EXPECT_TRUE(skin.report.plan.on(Effect::Skin));
  EXPECT_EQ(skin.report.work.skinRecords, 1u);
  EXPECT_TRUE(skin.level.meta.bakedEffects & format::kBakedSkin);
  // Forced off: the skin material is packed as a plain one.
  BakeOptions off = glim::test::fastBakeOptions();
  off.effects[size_t(Effect::Skin)] = EffectMode::Off;
  Baked noSkin = bake(s, off);
  EXPECT_TRUE(noSkin.level.skins.empty());
  EXPECT_TRUE(noSkin.report.plan[Effect::Skin].forced);
}

TEST(Plan, WithoutLightmappedInstancesNoLightmap) {
  Scene s = baseScene();
  addSky(s);
  for (Mesh& m : s.meshes)
    for (Primitive& p : m.primitives) p.uv1.clear();
  for (Instance& i : s.instances) i.lightmapped = false;
  auto plan = planBake(s, glim::test::fastBakeOptions());
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(plan->on(Effect::Lightmap));
  EXPECT_NE((*plan)[Effect::Lightmap].reason.find("TEXCOORD_1"), std::string::npos);
  EXPECT_TRUE(plan->on(Effect::Probes)) << "the static meshes are probe-lit";
  Baked b = bake(s, glim::test::fastBakeOptions());
  EXPECT_EQ(b.report.work.lightmapTexels, 0u);
  EXPECT_EQ(b.report.work.emissiveRays + b.report.work.bounceRays, 0u);
  EXPECT_TRUE(b.level.lightmapPages.empty());
  EXPECT_FALSE(b.level.meta.bakedEffects & format::kBakedLightmap);
  EXPECT_GT(b.report.work.probes, 0u);
}

TEST(Plan, WithoutASkyNoEnvironment) {
  Scene s = baseScene();
  addSun(s);
  Baked b = bake(s, glim::test::fastBakeOptions());
  EXPECT_FALSE(b.report.plan.on(Effect::Environment));
  EXPECT_FALSE(b.level.hasEnvironment);
  EXPECT_EQ(b.report.work.environmentTexels, 0u);
}

TEST(Plan, EveryDecisionAgreesWithTheWorkTheBakeDid) {
  Scene s = baseScene();
  addSky(s);
  addSun(s);
  addDynamic(s, {2, 0, 2});
  Baked b = bake(s, glim::test::fastBakeOptions());
  const BakePlan& p = b.report.plan;
  const BakeWork& w = b.report.work;
  EXPECT_EQ(p.on(Effect::Lightmap), w.lightmapTexels > 0);
  EXPECT_EQ(p.on(Effect::EmissivePass), w.emissiveRays > 0);
  EXPECT_EQ(p.on(Effect::Bounces), w.bounceRays > 0);
  EXPECT_EQ(p.on(Effect::DirectLight), w.lightSamples > 0);
  EXPECT_EQ(p.on(Effect::StaticShadow), w.distanceFieldTexels > 0);
  EXPECT_EQ(p.on(Effect::Probes), w.probes > 0);
  EXPECT_EQ(p.on(Effect::Skin), w.skinRecords > 0);
  EXPECT_EQ(p.on(Effect::Environment), w.environmentTexels > 0);
  EXPECT_TRUE(p.on(Effect::DynamicShadow));
  // The plan is in the level's META, as the JSON of planBake().
  EXPECT_EQ(metaValue(b.level, "plan"), p.json(0));
}

TEST(Plan, ForcedProbesOverAnEmptyVolumeMatchAScenePlacedThere) {
  // The same scene with a dynamic object spanning the whole scene's bounds needs probes in
  // exactly the volume that forcing them on places: the grids are identical.
  Scene s = baseScene();
  addSky(s);
  BakeOptions o = glim::test::fastBakeOptions();
  o.effects[size_t(Effect::Probes)] = EffectMode::On;
  Baked forced = bake(s, o);
  ASSERT_FALSE(forced.level.probeGrids.empty());
  EXPECT_TRUE(forced.report.plan[Effect::Probes].forced);
  Scene needs = baseScene();
  addSky(needs);
  Instance dyn;  // the ground's mesh again, dynamic: same bounds as the whole scene
  dyn.mesh = 0;
  dyn.dynamic = true;
  needs.instances.push_back(dyn);
  // and the box spans the same height: a dynamic copy of it too
  Instance dyn2 = dyn;
  dyn2.mesh = 1;
  needs.instances.push_back(dyn2);
  Baked natural = bake(needs, glim::test::fastBakeOptions());
  ASSERT_EQ(natural.level.probeGrids.size(), forced.level.probeGrids.size());
  EXPECT_EQ(natural.level.probeGrids, forced.level.probeGrids);
  // Above the ground the probes see the sky: only those inside the box are invalid.
  EXPECT_GT(forced.report.probes, 0u);
  EXPECT_EQ(forced.report.invalidProbes, natural.report.invalidProbes);
  EXPECT_LE(forced.report.invalidProbes * 4, forced.report.probes);
  EXPECT_EQ(forced.report.work.probes, natural.report.work.probes);
}

TEST(Plan, ForcingAnImpossibleEffectOnIsAnErrorNamingIt) {
  Scene s = baseScene();  // no sun, no sky, no skin
  for (Effect e : {Effect::StaticShadow, Effect::Skin, Effect::Environment}) {
    BakeOptions o = glim::test::fastBakeOptions();
    o.effects[size_t(e)] = EffectMode::On;
    auto plan = planBake(s, o);
    ASSERT_FALSE(plan.ok()) << effectName(e);
    EXPECT_NE(plan.message().find(std::string("--effect ") + effectName(e) + "=on"), std::string::npos) << plan.message();
  }
}

TEST(Plan, ForcingTheEmissivePassOffLeavesTheSkyOut) {
  Scene s = baseScene();
  addSky(s);
  BakeOptions o = glim::test::fastBakeOptions();
  o.effects[size_t(Effect::EmissivePass)] = EffectMode::Off;
  Baked b = bake(s, o);
  EXPECT_EQ(b.report.work.emissiveRays, 0u);
  EXPECT_EQ(b.report.work.bounceRays, 0u) << "no light: nothing to bounce";
  EXPECT_NE(b.report.plan[Effect::EmissivePass].reason.find("forced off"), std::string::npos);
}

TEST(Plan, JsonIsStable) {
  Scene s = baseScene();
  addSky(s);
  addSun(s);
  addDynamic(s, {2, 0, 2});
  auto a = planBake(s, glim::test::fastBakeOptions());
  auto b = planBake(s, glim::test::fastBakeOptions());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->json(), b->json());
  auto ea = estimateBake(s, *a, format::Target::Pc, 1e6);
  auto eb = estimateBake(s, *b, format::Target::Pc, 1e6);
  ASSERT_TRUE(ea.ok() && eb.ok());
  EXPECT_EQ(ea->json(), eb->json());
  EXPECT_GT(ea->texels, 0u);
  EXPECT_GT(ea->rays, 0u);
  EXPECT_DOUBLE_EQ(ea->seconds, double(ea->rays) / 1e6);
}

TEST(OptionTable, ErrorsNameTheOptionAndTheRange) {
  BakeOptions o;
  const BakeOptionSpec* cube = findBakeOption("--cube-res");
  ASSERT_NE(cube, nullptr);
  Status st = applyBakeOption(o, *cube, "0");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("--cube-res must be an integer in [1, 512], got '0'"), std::string::npos) << st.message();
  EXPECT_FALSE(applyBakeOption(o, *cube, "12x").ok());
  EXPECT_TRUE(applyBakeOption(o, *cube, "24").ok());
  EXPECT_EQ(o.cubeResolution, 24);
  st = applyBakeOption(o, *findBakeOption("texels-per-meter"), "0");
  EXPECT_NE(st.message().find("(0, 10000]"), std::string::npos) << st.message();
  st = applyBakeOption(o, *findBakeOption("sampler"), "sphere");
  EXPECT_NE(st.message().find("cube or hemisphere"), std::string::npos) << st.message();
  st = applyBakeOption(o, *findBakeOption("effect"), "metals=on");
  EXPECT_FALSE(st.ok()) << "metals are decided, not forced";
  EXPECT_TRUE(applyBakeOption(o, *findBakeOption("effect"), "probes=off").ok());
  EXPECT_EQ(o.effect(Effect::Probes), EffectMode::Off);
  EXPECT_TRUE(applyBakeOption(o, *findBakeOption("target"), "ios,pc").ok());
  ASSERT_EQ(o.targets.size(), 2u);
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("target"), "ios,ios").ok());
  std::vector<std::string> rest;
  const char* argv[] = {"bake", "scene.gltf", "--nonsense", "1"};
  st = parseBakeArgs(4, const_cast<char**>(argv), 1, o, rest, {}, {});
  EXPECT_NE(st.message().find("unknown option --nonsense"), std::string::npos) << st.message();
}

TEST(OptionTable, ValidationOfProgramOptionsUsesTheSameRanges) {
  BakeOptions o;
  o.shadowMapResolution = 3;
  Status st = validateBakeOptions(o);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("--shadow-map-res must be an integer in [16, 16384]"), std::string::npos) << st.message();
  o = BakeOptions{};
  o.bounces = -7;
  EXPECT_FALSE(validateBakeOptions(o).ok());
  o = BakeOptions{};
  EXPECT_TRUE(validateBakeOptions(o).ok()) << "unset values are the presets'";
}

TEST(OptionTable, HelpSaysWhatEveryOptionDoesItsDefaultAndItsRange) {
  const std::string help = "\n" + bakeOptionsHelp(1000);  // no wrapping: one block per option
  for (const BakeOptionSpec& s : bakeOptionTable()) {
    // The option's own line (another's help may name it).
    const size_t at = help.find("\n  --" + std::string(s.name) + (s.metavar.empty() ? "\n" : " "));
    ASSERT_NE(at, std::string::npos) << s.name;
    const size_t next = help.find("\n  --", at + 1);
    const std::string block = help.substr(at, next == std::string::npos ? std::string::npos : next - at);
    EXPECT_GT(block.size(), s.name.size() + 30) << "no help text: " << block;
    if (s.type == OptionType::Int || s.type == OptionType::Number) {
      EXPECT_NE(block.find("Allowed: "), std::string::npos) << block;
    }
    if (s.resolved) {
      EXPECT_NE(block.find("Default:"), std::string::npos) << block;
    }
  }
  // Generated from the preset table, not written twice.
  EXPECT_NE(help.find("Default: draft 16, default 32, high 64."), std::string::npos) << help;
}

TEST(BakeTargets, OneBakePackedPerTargetEqualsSingleTargetBakes) {
  Scene s = baseScene();
  addSky(s);
  addSun(s);
  addDynamic(s, {2, 0, 2});
  const std::vector<format::Target> targets = {format::Target::Ios, format::Target::Mac, format::Target::Pc};
  std::vector<BakeReport> reports;
  auto levels = bakeLevels(s, glim::test::fastBakeOptions(), targets, reports);
  ASSERT_TRUE(levels.ok()) << levels.message();
  ASSERT_EQ(levels->size(), 3u);
  EXPECT_FALSE(reports[0].sharedLighting);
  EXPECT_TRUE(reports[1].sharedLighting && reports[2].sharedLighting) << "the small atlas fits every target's page";
  EXPECT_EQ(reports[1].work.bounceRays, 0u);
  for (size_t t = 0; t < targets.size(); ++t) {
    BakeOptions one = glim::test::fastBakeOptions();
    one.pack.target = targets[t];
    Baked single = bake(s, one);
    auto multi = pack::encodeLevel((*levels)[t]);
    ASSERT_TRUE(multi.ok());
    EXPECT_EQ(*multi, single.bytes) << format::targetName(targets[t]);
    EXPECT_EQ((*levels)[t].target, targets[t]);
  }
}

// glimcook plan / bake on a generated level, as a user runs them.
TEST(PlanCli, JsonIsStableAndErrorsExitOne) {
  const std::string bin = std::string(GLIM_BIN_DIR);
  if (!std::filesystem::exists(bin + "/glimcook") || !std::filesystem::exists(bin + "/glim-make-sample"))
    GTEST_SKIP() << "glimcook not built";
  const std::string dir = testing::TempDir() + "/plan_cli";
  std::filesystem::create_directories(dir);
  ASSERT_EQ(runCommand(bin + "/glim-make-sample courtyard -o " + dir + "/c > /dev/null"), 0);
  const std::string scene = dir + "/c/courtyard.gltf";
  const std::string plan = bin + "/glimcook plan " + scene + " --quality draft --json --rays-per-second 5e6";
  ASSERT_EQ(runCommand(plan + " > " + dir + "/a.json"), 0);
  ASSERT_EQ(runCommand(plan + " --threads 1 > " + dir + "/b.json"), 0);
  const std::string a = readFile(dir + "/a.json");
  EXPECT_EQ(a, readFile(dir + "/b.json"));
  for (const char* key : {"\"effects\"", "\"emissive-pass\"", "\"estimate\"", "\"raysPerPass\"", "\"timing\"", "\"instances\""})
    EXPECT_NE(a.find(key), std::string::npos) << key;
  EXPECT_EQ(runCommand(bin + "/glimcook plan " + scene + " --cube-res 0 2> " + dir + "/err.txt"), 1);
  EXPECT_NE(readFile(dir + "/err.txt").find("--cube-res must be an integer in [1, 512]"), std::string::npos);
  EXPECT_EQ(runCommand(bin + "/glimcook bake " + scene + " -o " + dir + "/x.glim --frobnicate 2> " + dir + "/err2.txt"), 1);
  EXPECT_NE(readFile(dir + "/err2.txt").find("unknown option --frobnicate"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.glim"));
  // Bake once for two targets; verify prints the plan stored in each level.
  const std::string small = " --texels-per-meter 1 --cube-res 4 --bounces 1 --shadow-map-res 512";
  ASSERT_EQ(runCommand(bin + "/glimcook bake " + scene + small + " --target ios,pc -o " + dir + "/levels > " + dir + "/bake.txt 2>&1"), 0)
      << readFile(dir + "/bake.txt");
  EXPECT_NE(readFile(dir + "/bake.txt").find("lighting shared with an earlier target"), std::string::npos);
  ASSERT_EQ(runCommand(bin + "/glimcook verify " + dir + "/levels/courtyard-ios.glim > " + dir + "/verify.txt"), 0);
  const std::string verify = readFile(dir + "/verify.txt");
  EXPECT_NE(verify.find("plan:\n  emissive-pass: on - "), std::string::npos) << verify;
  EXPECT_NE(verify.find("  dynamic-shadow: on - "), std::string::npos) << verify;
  ASSERT_EQ(runCommand(bin + "/glimcook verify --json " + dir + "/levels/courtyard-pc.glim > " + dir + "/verify.json"), 0);
  EXPECT_NE(readFile(dir + "/verify.json").find("\"plan\": {\"version\":1,"), std::string::npos);
  EXPECT_EQ(runCommand(bin + "/glimcook bake --help > " + dir + "/help.txt"), 0);
  EXPECT_NE(readFile(dir + "/help.txt").find("--interpolation-threshold T"), std::string::npos);
}

}  // namespace

namespace {

TEST(Sweep, OneRowPerSettingErrorFallsWithCubeResolutionAndTheSvgParses) {
  Scene s = baseScene();
  addSky(s);
  addSun(s);
  addDynamic(s, {2, 0, 2});
  SweepOptions so;
  so.base = glim::test::fastBakeOptions();
  // The reference's own settings but for the cube resolution: its row must come out exact.
  so.base.quality = BakeQuality::High;
  so.base.bounces = -1;
  so.base.autoEpsilon = 1e-5;
  so.base.interpolationPasses = 0;
  so.base.staticShadowRays = true;
  so.knobs = {{"cube-res", {"2", "4", "8", "24"}}};
  so.outDir = testing::TempDir() + "/sweep_tiny";
  std::filesystem::remove_all(so.outDir);
  so.referenceCubeRes = 24;
  so.sceneKey = "tiny-scene";
  std::vector<std::string> progress;
  so.progress = [&](const std::string& l) { progress.push_back(l); };
  auto r = runSweep(s, so);
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->rows.size(), 5u);
  EXPECT_TRUE(r->rows[0].reference);
  EXPECT_FALSE(r->referenceReused);
  EXPECT_EQ(progress.size(), 2u + 4u) << "a line for the reference bake and its result, one per setting";
  const double e2 = sweepMetric(r->rows[1], "rmse"), e4 = sweepMetric(r->rows[2], "rmse"), e8 = sweepMetric(r->rows[3], "rmse");
  EXPECT_GT(e2, e4);
  EXPECT_GT(e4, e8);
  EXPECT_GT(e8, 0.0);
  EXPECT_LT(sweepMetric(r->rows[4], "rmse"), e8) << "the reference's resolution, with independent noise";
  EXPECT_GT(sweepMetric(r->rows[4], "rmse"), 0.0) << "the reference has a seed of its own";
  for (size_t i = 1; i < 5; ++i) {
    EXPECT_GT(r->rows[i].seconds, 0.0);
    EXPECT_GE(sweepMetric(r->rows[i], "max"), sweepMetric(r->rows[i], "rmse"));
    EXPECT_FALSE(std::isnan(sweepMetric(r->rows[i], "probe_rmse")));
  }
  ASSERT_TRUE(writeSweepOutputs(so.outDir, r->rows, "rmse", "tiny").ok());
  const std::string csv = readFile(so.outDir + "/sweep.csv");
  size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 5u) << csv;
  EXPECT_NE(csv.find("seconds"), std::string::npos);
  EXPECT_NE(csv.find("rmse"), std::string::npos);
  xmlDocPtr doc = xmlReadFile((so.outDir + "/sweep.svg").c_str(), nullptr, XML_PARSE_NONET);
  ASSERT_NE(doc, nullptr) << "sweep.svg is not XML";
  xmlFreeDoc(doc);
  // Again: the reference comes from the cache.
  auto again = runSweep(s, so);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->referenceReused);
  EXPECT_EQ(sweepMetric(again->rows[3], "rmse"), e8) << "same input, same bytes, same error";
  // The reference's own settings and seed, compared texel for texel: exact.
  {
    SweepOptions same = so;
    same.base.cubeResolution = 24;
    same.knobs = {{"seed", {std::to_string(so.base.seed + 1000003u)}}};
    auto exact = runSweep(s, same);
    ASSERT_TRUE(exact.ok()) << exact.message();
    ASSERT_EQ(exact->rows.size(), 2u);
    EXPECT_TRUE(exact->referenceReused);
    EXPECT_LT(sweepMetric(exact->rows[1], "rmse"), 1e-4);
    EXPECT_LT(sweepMetric(exact->rows[1], "max"), 1e-3);
  }
  // A corrupted cache is refused by name when given as the reference.
  std::string bytes = readFile(so.outDir + "/reference.bin");
  bytes[bytes.size() / 2] ^= 0x5a;
  std::ofstream(so.outDir + "/bad.bin", std::ios::binary) << bytes;
  so.referenceFile = so.outDir + "/bad.bin";
  auto bad = runSweep(s, so);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("bad.bin"), std::string::npos) << bad.message();
  // Knobs that are not options are refused before any bake.
  so.referenceFile.clear();
  so.knobs = {{"dump", {"x"}}};
  EXPECT_FALSE(runSweep(s, so).ok());
  so.knobs = {{"cube-res", {"0"}}};
  auto range = runSweep(s, so);
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.message().find("[1, 512]"), std::string::npos) << range.message();
}

}  // namespace

TEST(OptionTable, BounceConvergenceFollowsThePresetTableAndThePlanNamesItOnlyWhenOn) {
  // The presets re-chosen from the sweeps (docs/accuracy-vs-time.md): tail and a quarter of the
  // later passes' rays at draft and default, the tail with every ray at high.
  const double share[] = {0.25, 0.25, 1.0};
  int i = 0;
  for (BakeQuality q : {BakeQuality::Draft, BakeQuality::Default, BakeQuality::High}) {
    BakeOptions o;
    o.quality = q;
    const BakeSettings s = resolveSettings(o);
    EXPECT_TRUE(s.bounceExtrapolation);
    EXPECT_EQ(s.laterPassRays, share[i++]);
    // Forced off: the plan keeps the bytes it had before the options existed.
    o.bounceExtrapolation = false;
    o.laterPassRays = 1.0;
    BakePlan plan;
    plan.settings = resolveSettings(o);
    EXPECT_EQ(plan.json().find("bounceExtrapolation"), std::string::npos) << "off: the plan keeps its bytes";
    EXPECT_EQ(plan.json().find("laterPassRays"), std::string::npos);
  }
  BakeOptions o;
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("later-pass-rays"), "0").ok());
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("later-pass-rays"), "1.5").ok());
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("bounce-extrapolation"), "yes").ok());
  o.quality = BakeQuality::High;
  ASSERT_TRUE(applyBakeOption(o, *findBakeOption("later-pass-rays"), "0.25").ok());
  ASSERT_TRUE(applyBakeOption(o, *findBakeOption("bounce-extrapolation"), "on").ok());
  BakePlan plan;
  plan.settings = resolveSettings(o);
  EXPECT_TRUE(plan.settings.bounceExtrapolation);
  EXPECT_EQ(plan.settings.laterPassRays, 0.25);
  EXPECT_NE(plan.json().find("\"bounceExtrapolation\": true"), std::string::npos);
  EXPECT_NE(plan.json().find("\"laterPassRays\": 0.25"), std::string::npos);
  EXPECT_NE(bakeOptionsHelp().find("--later-pass-rays F"), std::string::npos);
}
