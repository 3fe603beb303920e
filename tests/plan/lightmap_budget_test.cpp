// The lightmap density from a budget (cooker/plan/lightmap_policy.h, docs/bake.md
// "Density and probes"): a 2 m room and the 40 m sample courtyard given the same
// --lightmap-budget both bake within 10 % of it; without flags the target's budget
// gives both a 2 m room and a 200 m courtyard sensible densities; the predictor is
// the texel stage's own count; --texels-per-meter and a node's texelsPerMeter force
// theirs; the policy follows the chosen density; the choice does not depend on the
// thread count; FlightHelmet's atlas is at least 70 % valid texels.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tests/support/scene_builders.h"
#include "cooker/atlas/atlas.h"
#include "cooker/atlas/count_texels.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/import/import.h"
#include "cooker/pack/target_profile.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"
#include "tests/support/run_tool.h"

using glim::test::runCommand;

namespace {

using namespace glim;
using namespace glim::cook;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// A closed 2 m room (six faces facing in) with a 0.5 m block on its floor, neither with
// lightmap UVs: both get generated ones.
Scene room() {
  Scene s;
  s.sourcePath = "room.gltf";
  const int grey = test::addMaterial(s, glm::vec3(0.7f));
  test::addBox(s, glm::vec3(0.0f), glm::vec3(2.0f), /*inward=*/true, grey);
  test::addBox(s, glm::vec3(0.5f, 0.0f, 0.5f), glm::vec3(1.0f, 0.5f, 1.0f), /*inward=*/false, grey);
  for (Mesh& m : s.meshes)
    for (Primitive& p : m.primitives) p.uv1.clear();
  for (Instance& i : s.instances) i.lightmapped = false;
  return s;
}

// The generated sample courtyard (glim-make-sample), imported without its images.
std::optional<Scene> courtyard() {
  const std::string bin = std::string(GLIM_BIN_DIR) + "/glim-make-sample";
  if (!std::filesystem::exists(bin)) return std::nullopt;
  const std::string dir = testing::TempDir() + "/budget_courtyard";
  if (!std::filesystem::exists(dir + "/courtyard.gltf") && runCommand(bin + " courtyard -o " + dir + " > /dev/null") != 0)
    return std::nullopt;
  ImportOptions io;
  io.loadImages = false;
  auto s = importScene(dir + "/courtyard.gltf", io);
  if (!s) return std::nullopt;
  return std::move(*s);
}

// What the bake gets: the atlas at the chosen density, the texel stage's valid texels before
// and after the back-face test.
struct Baked {
  size_t rasterised = 0, valid = 0, predicted = 0;
  AtlasLayout atlas;
};
Baked texelsOf(const Scene& s, format::Target target = format::Target::Pc) {
  Baked b;
  AtlasOptions ao;
  ao.texelsPerMeter = s.lightmapDensity->texelsPerMeter;
  ao.maxPageSize = int(pack::targetProfile(target).maxLightmapPage);
  auto atlas = packAtlas(s, ao);
  EXPECT_TRUE(atlas.ok()) << (atlas.ok() ? "" : atlas.message());
  if (!atlas) return b;
  b.atlas = *atlas;
  b.predicted = countAtlasTexels(s, *atlas);
  TexelSet texels = rasterizeTexels(s, *atlas);
  b.rasterised = texels.stats().valid();
  auto capture = makeEmbreeCapture(s);
  EXPECT_TRUE(capture.ok());
  if (!capture) return b;
  BackFaceOptions bo;
  bo.normalOffset = defaultNormalOffset(s);
  invalidateBackFacingTexels(texels, **capture, bo);
  b.valid = texels.stats().valid();
  return b;
}

TEST(LightmapBudget, ARoomAndTheCourtyardWithTheSameBudgetGetItsTexels) {
  auto court = courtyard();
  if (!court) GTEST_SKIP() << "glim-make-sample not built";
  for (double budget : {16384.0, 65536.0}) {
    Scene r = room();
    Scene c = *court;
    BakeOptions o;
    o.lightmapBudget = budget;
    auto pr = prepareLightmaps(r, o);
    auto pc = prepareLightmaps(c, o);
    ASSERT_TRUE(pr.ok()) << pr.message();
    ASSERT_TRUE(pc.ok()) << pc.message();
    for (const Scene* s : {&r, &c}) {
      const LightmapDensity& d = *s->lightmapDensity;
      EXPECT_EQ(d.source, "--lightmap-budget");
      EXPECT_EQ(d.budget, budget);
      EXPECT_LE(double(d.texels), budget) << s->sourcePath;
      EXPECT_GE(double(d.texels), 0.9 * budget) << s->sourcePath << ": " << describeDensity(d);
      const Baked b = texelsOf(*s);
      EXPECT_EQ(b.predicted, d.texels) << "the search counted the atlas the bake packs";
      EXPECT_EQ(b.rasterised, b.predicted) << "the predictor counts what the texel stage rasterises";
      EXPECT_GE(double(b.valid), 0.9 * budget) << s->sourcePath << ": " << b.valid << " valid after the back-face test";
      EXPECT_LE(double(b.valid), budget);
      std::printf("budget %.0f: %s: %s; %zu valid after the back-face test\n", budget, s->sourcePath.c_str(),
                  describeDensity(d).c_str(), b.valid);
    }
    // The planned density is the chosen one, and says where it came from.
    auto plan = planBake(c, o);
    ASSERT_TRUE(plan.ok()) << plan.message();
    EXPECT_EQ(plan->settings.texelsPerMeter, c.lightmapDensity->texelsPerMeter);
    EXPECT_EQ(plan->settings.lightmapBudget, budget);
    EXPECT_TRUE(has(plan->json(0), "\"lightmapBudget\":" + std::to_string(int(budget)))) << plan->json(0);
    // The room is 2 m, the courtyard 40 m: the same texels make very different densities.
    EXPECT_GT(r.lightmapDensity->texelsPerMeter, 5.0f * c.lightmapDensity->texelsPerMeter);
  }
}

TEST(LightmapBudget, WithoutFlagsTheTargetsBudgetSuitsARoomAndA200mCourtyard) {
  auto court = courtyard();
  if (!court) GTEST_SKIP() << "glim-make-sample not built";
  // The sample is 40 m across and brings its own 6 texels/m; five times larger and without it.
  Scene big = *court;
  big.texelsPerMeter.reset();
  glm::mat4 five(5.0f);
  five[3][3] = 1.0f;
  for (Instance& i : big.instances) i.transform = five * i.transform;
  Scene r = room();
  for (format::Target target : {format::Target::Pc, format::Target::Ios}) {
    const double budget = pack::defaultLightmapBudget(target);
    for (Scene* s : {&r, &big}) {
      BakeOptions o;
      o.pack.target = target;
      auto p = prepareLightmaps(*s, o);
      ASSERT_TRUE(p.ok()) << p.message();
      const LightmapDensity& d = *s->lightmapDensity;
      EXPECT_EQ(d.source, std::string("the ") + pack::targetProfile(target).name + " target's default lightmap budget");
      EXPECT_EQ(d.budget, budget);
      EXPECT_LE(double(d.texels), budget);
      EXPECT_GE(double(d.texels), 0.9 * budget) << describeDensity(d);
      EXPECT_LE(d.pages, 1) << "one page of the target";
      std::printf("%s, %s: %s\n", s == &r ? "2 m room" : "200 m courtyard", pack::targetProfile(target).name,
                  describeDensity(d).c_str());
    }
    // A room gets centimetre texels, the 200 m courtyard some per metre: neither the old
    // fixed 4 texels/m (1,412 texels for a 2 m box) nor a density the page cannot hold.
    EXPECT_GT(r.lightmapDensity->texelsPerMeter, 64.0f);
    EXPECT_LT(r.lightmapDensity->texelsPerMeter, 1000.0f);
    EXPECT_GT(big.lightmapDensity->texelsPerMeter, 0.5f);
    EXPECT_LT(big.lightmapDensity->texelsPerMeter, 8.0f);
  }
  // The courtyard as generated keeps its own extras.glim.texelsPerMeter.
  Scene c = *court;
  ASSERT_TRUE(prepareLightmaps(c, BakeOptions{}).ok());
  EXPECT_EQ(c.lightmapDensity->texelsPerMeter, 6.0f);
  EXPECT_EQ(c.lightmapDensity->source, "extras.glim.texelsPerMeter");
  EXPECT_EQ(c.lightmapDensity->budget, 0.0);
}

TEST(LightmapBudget, GivenDensitiesWinAndNodesKeepTheirs) {
  Scene s = room();
  BakeOptions o;
  o.texelsPerMeter = 8.0f;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  EXPECT_EQ(s.lightmapDensity->texelsPerMeter, 8.0f);
  EXPECT_EQ(s.lightmapDensity->source, "--texels-per-meter");
  EXPECT_EQ(s.lightmapDensity->steps, 0);
  // Both at once: an error naming both.
  o.lightmapBudget = 4096;
  auto both = prepareLightmaps(s, o);
  ASSERT_FALSE(both.ok());
  EXPECT_TRUE(has(both.message(), "--texels-per-meter and --lightmap-budget")) << both.message();
  // A node's own density: its instance gets it, the rest share what is left of the budget.
  Scene n = room();
  n.instances[1].texelsPerMeter = 64.0f;
  BakeOptions b;
  b.lightmapBudget = 32768;
  ASSERT_TRUE(prepareLightmaps(n, b).ok());
  EXPECT_TRUE(has(n.instances[1].lightmapReason, "64 texels/m (the node's extras.glim.texelsPerMeter)"))
      << n.instances[1].lightmapReason;
  const Baked baked = texelsOf(n);
  const AtlasEntry& block = baked.atlas.entries[size_t(baked.atlas.entryOfInstance[1])];
  const AtlasEntry& walls = baked.atlas.entries[size_t(baked.atlas.entryOfInstance[0])];
  EXPECT_EQ(block.texelsPerMeter, 64.0f);
  EXPECT_EQ(walls.texelsPerMeter, n.lightmapDensity->texelsPerMeter);
  EXPECT_LT(walls.texelsPerMeter, 64.0f);
  EXPECT_LE(double(n.lightmapDensity->texels), 32768.0);
  EXPECT_GE(double(n.lightmapDensity->texels), 0.9 * 32768.0);
}

TEST(LightmapBudget, ThePolicyDecidesAtTheChosenDensity) {
  // A 0.1 m cube beside the room: 0.06 m², lightmapped when the density gives it at least
  // 16 texels (above ~16 texels/m), probe-lit below.
  for (double budget : {2048.0, 262144.0}) {
    Scene s = room();
    test::addBox(s, glm::vec3(3.0f, 0.0f, 0.0f), glm::vec3(3.1f, 0.1f, 0.1f), false, 0);
    s.meshes.back().primitives[0].uv1.clear();
    s.instances.back().lightmapped = false;
    BakeOptions o;
    o.lightmapBudget = budget;
    ASSERT_TRUE(prepareLightmaps(s, o).ok());
    const float T = s.lightmapDensity->texelsPerMeter;
    const Instance& cube = s.instances.back();
    char at[64];
    std::snprintf(at, sizeof at, " texels at %g texels/m", double(T));
    EXPECT_TRUE(has(cube.lightmapReason, at)) << cube.lightmapReason << " / " << T;
    const bool small = 0.06 * double(T) * double(T) < 16.0;
    EXPECT_EQ(cube.lightmapped, !small) << cube.lightmapReason;
    EXPECT_EQ(budget > 10000.0, cube.lightmapped) << "the small budget's density makes it small";
    EXPECT_LE(double(s.lightmapDensity->texels), budget);
  }
}

TEST(LightmapBudget, TheChoiceDoesNotDependOnTheThreadCount) {
  Scene a = room(), b = room();
  BakeOptions o;
  o.lightmapBudget = 50000;
  o.threads = 1;
  ASSERT_TRUE(prepareLightmaps(a, o).ok());
  o.threads = 2;
  ASSERT_TRUE(prepareLightmaps(b, o).ok());
  EXPECT_EQ(a.lightmapDensity->texelsPerMeter, b.lightmapDensity->texelsPerMeter);
  EXPECT_EQ(a.lightmapDensity->texels, b.lightmapDensity->texels);
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const Primitive &p = a.meshes[m].primitives[0], &q = b.meshes[m].primitives[0];
    ASSERT_EQ(p.uv1.size(), q.uv1.size());
    EXPECT_EQ(0, std::memcmp(p.uv1.data(), q.uv1.data(), p.uv1.size() * sizeof(p.uv1[0])));
  }
}

TEST(LightmapBudget, FlightHelmetFillsSeventyPercentOfItsPage) {
  const std::string path = std::string(GLIM_SHARED_DIR) + "/assets/khronos/FlightHelmet/glTF/FlightHelmet.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  ImportOptions io;
  io.loadImages = false;
  auto s = importScene(path, io);
  ASSERT_TRUE(s.ok()) << s.message();
  // bench_unwrap's density (docs/performance.md "Unwrap"). At lower densities the 2-texel
  // gaps weigh more: at 347 texels/m (a budget of 262144) the charts' texels are 71 % of
  // their texels grown by one (the most any packing could reach), and the packer gets 66 %.
  BakeOptions o;
  o.texelsPerMeter = 512.0f;
  ASSERT_TRUE(prepareLightmaps(*s, o).ok());
  const LightmapDensity& d = *s->lightmapDensity;
  EXPECT_EQ(d.pages, 1);
  EXPECT_GE(d.occupancy, 0.70) << describeDensity(d);
  std::printf("FlightHelmet: %s\n", describeDensity(d).c_str());
}

}  // namespace
