// Probe placement and bake against analytic answers: grid rules, open sky over a
// plane, a probe inside a closed box and its push-out, the default spacing, a small closed
// room's probes, the sun test, determinism, probes.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/scene_builders.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/probes/bake_probes.h"
#include "cooker/probes/encode_probes.h"
#include "cooker/probes/probes_csv.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/radiosity/sky.h"
#include "runtime/math/probe_codec.h"
#include "runtime/math/probe_sampling.h"

namespace {

using namespace glim::cook;
using glim::test::addBox;
using glim::test::addGround;
using glim::test::addMaterial;
constexpr double kPi = 3.14159265358979323846;

RadianceFn skyOnly(const Scene& s) {
  return [&s](const SurfaceHit& hit, const glm::vec3& dir) {
    return hit.kind == SurfaceHit::Kind::Miss ? skyRadiance(s.sky, dir) : glm::vec3(0.0f);
  };
}

std::unique_ptr<RadianceCapture> captureOf(const Scene& s) {
  auto c = makeEmbreeCapture(s);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.message());
  return c.ok() ? std::move(c.value()) : nullptr;
}

TEST(ProbeGrid, VolumeLatticeIsCentredWithFloorPlusOneProbes) {
  Scene s;
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(10.0f, 0.0f, 5.0f), 2.0f});
  auto p = placeProbeGrids(s, {});
  ASSERT_TRUE(p.ok()) << p.message();
  ASSERT_EQ(p->grids.size(), 1u);
  const ProbeGridLayout& g = p->grids[0];
  EXPECT_EQ(g.counts, glm::ivec3(6, 1, 3));
  EXPECT_EQ(g.origin, glm::vec3(0.0f, 0.0f, 0.5f));  // z: 4 m of lattice centred in 5 m
  EXPECT_EQ(g.spacing, glm::vec3(2.0f));
  EXPECT_EQ(g.position(g.probeCount() - 1), glm::vec3(10.0f, 0.0f, 4.5f));
  EXPECT_TRUE(p->warnings.empty());
}

TEST(ProbeGrid, DefaultVolumeCoversProbeLitAndDynamicContentOnly) {
  Scene s;
  addGround(s, 100.0f, addMaterial(s, glm::vec3(0.5f)));  // lightmapped: not probe-lit
  addBox(s, glm::vec3(0.0f), glm::vec3(1.0f), false, 0);
  s.instances.back().lightmapped = false;  // a static mesh without lightmap UVs
  addBox(s, glm::vec3(4.0f, 0.0f, 0.0f), glm::vec3(5.0f, 2.0f, 1.0f), false, 0);
  s.instances.back().dynamic = true;
  const Bounds b = probeLitBounds(s);
  EXPECT_EQ(b.min, glm::vec3(0.0f));
  EXPECT_EQ(b.max, glm::vec3(5.0f, 2.0f, 1.0f));
  auto p = placeProbeGrids(s, {});
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p->grids.size(), 1u);
  // [-1, 6] x [-1, 3] x [-1, 2] at 2 m: 4 x 3 x 2 probes, centred.
  EXPECT_EQ(p->grids[0].counts, glm::ivec3(4, 3, 2));
  EXPECT_EQ(p->grids[0].origin, glm::vec3(-0.5f, -1.0f, -0.5f));
}

TEST(ProbeGrid, NothingToLightMeansNoGridAndANote) {
  Scene s;
  addGround(s, 10.0f, addMaterial(s, glm::vec3(0.5f)));
  auto p = placeProbeGrids(s, {});
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p->grids.empty());
  ASSERT_EQ(p->notes.size(), 1u);
  EXPECT_NE(p->notes[0].find("skipped"), std::string::npos);
}

TEST(ProbeGrid, CapWidensTheSpacingAndWarns) {
  Scene s;
  s.sourcePath = "/levels/big.gltf";
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(1000.0f), 1.0f});
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(1000.0f, 0.0f, 0.0f), 0.01f});  // flat: a line
  ProbePlacementOptions o;
  o.maxProbesPerGrid = 4096;
  auto p = placeProbeGrids(s, o);
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p->grids.size(), 2u);
  for (const ProbeGridLayout& g : p->grids) {
    EXPECT_LE(g.probeCount(), 4096u);
    EXPECT_GT(g.probeCount(), 2048u);  // widened, not collapsed
  }
  ASSERT_EQ(p->warnings.size(), 2u);
  EXPECT_NE(p->warnings[0].find("big.gltf: probe volume 0"), std::string::npos) << p->warnings[0];
}

TEST(ProbeGrid, NoAxisExceedsTheFormatsLimit) {
  bool widened = false;
  const ProbeGridLayout g = layoutProbeGrid(glm::vec3(0.0f), glm::vec3(1000.0f, 0.0f, 0.0f), 0.001f, 10000000, &widened);
  EXPECT_TRUE(widened);
  EXPECT_LE(g.counts.x, kMaxProbesPerAxis);
  EXPECT_GT(g.counts.x, kMaxProbesPerAxis / 2);
  EXPECT_EQ(g.counts.y, 1);
}

TEST(ProbeGrid, BadVolumesAreErrorsNamingTheFileAndVolume) {
  Scene s;
  s.sourcePath = "/levels/court.gltf";
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(1.0f), 2.0f});
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(1.0f), 0.0f});
  auto p = placeProbeGrids(s, {});
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.message().find("court.gltf: probe volume 1: spacing"), std::string::npos) << p.message();
  s.probeVolumes[1] = {glm::vec3(0.0f), glm::vec3(std::nanf(""), 1.0f, 1.0f), 1.0f};
  p = placeProbeGrids(s, {});
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.message().find("court.gltf: probe volume 1:"), std::string::npos) << p.message();
  ProbePlacementOptions o;
  o.defaultSpacing = -1.0f;
  EXPECT_FALSE(placeProbeGrids(s, o).ok());
}

TEST(ProbeBake, OpenSkyOverAPlaneSeesSkyAboveAndReflectionBelow) {
  // Uniform sky L over a grey plane of albedo a: from above 2π·Y0·L, from below the plane's
  // Lo = a·L, so L0 = 2π·Y0·L·(1 + a) and L1y = π·Y1·L·(1 − a).
  Scene s;
  const float a = 0.5f, L = 1.3f;
  addGround(s, 4000.0f, addMaterial(s, glm::vec3(a)));
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(L);
  s.probeVolumes.push_back({glm::vec3(-4.0f, 1.0f, -4.0f), glm::vec3(4.0f, 5.0f, 4.0f), 4.0f});
  AtlasOptions ao;
  ao.texelsPerMeter = 0.0025f;  // 20 x 20 texels over the plane
  auto atlas = packAtlas(s, ao);
  ASSERT_TRUE(atlas.ok());
  TexelSet texels = rasterizeTexels(s, *atlas);
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  invalidateBackFacingTexels(texels, *capture, {});
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  LightmapLighting lighting = bakeLightmap(s, *atlas, texels, *capture, ro);
  const RadianceFn fin = finalRadiance(s, *atlas, lighting);

  ProbeBakeOptions po;
  po.cubeResolution = 32;
  auto bake = bakeProbes(s, *capture, fin, {}, po);
  ASSERT_TRUE(bake.ok()) << bake.message();
  ASSERT_EQ(bake->grids.size(), 1u);
  EXPECT_EQ(bake->probes, 18u);  // 3 x 2 x 3
  EXPECT_EQ(bake->invalidProbes, 0u);
  const double l0 = 2.0 * kPi * glim::math::kShY0 * L * (1.0 + a);
  const double l1y = kPi * glim::math::kShY1 * L * (1.0 - a);
  const BakedProbeGrid& g = bake->grids[0];
  double worstL0 = 0.0, worstL1 = 0.0;
  for (size_t i = 0; i < g.sh.size(); ++i) {
    worstL0 = std::max(worstL0, std::fabs(g.sh[i].c[0].g - l0) / l0);
    worstL1 = std::max(worstL1, std::fabs(g.sh[i].c[1].g - l1y) / l1y);
    SCOPED_TRACE(testing::Message() << "probe " << i);
    EXPECT_EQ(g.valid[i], 1);
    EXPECT_EQ(g.shadow[i], 1.0f);  // no sun: lit
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(g.sh[i].c[0][c], l0, 0.003 * l0);
      EXPECT_NEAR(g.sh[i].c[1][c], l1y, 0.003 * l1y);
      EXPECT_NEAR(g.sh[i].c[2][c], 0.0, 0.005 * l0);
      EXPECT_NEAR(g.sh[i].c[3][c], 0.0, 0.005 * l0);
    }
  }
  std::printf("open sky over a plane, cube 32: L0 within %.3g %%, L1y within %.3g %% of the closed form\n",
              100.0 * worstL0, 100.0 * worstL1);
  // Through the level's storage and the run-time lookup, between the probes.
  const auto grids = makeProbeGrids(*bake);
  const glim::math::ProbeSample ps = glim::math::sampleProbes(grids, glm::vec3(1.0f, 2.2f, -3.0f));
  EXPECT_NEAR(ps.sh.c[0].g, l0, 0.004 * l0);
  EXPECT_NEAR(ps.sh.c[1].g, l1y, 0.004 * l1y);
}

TEST(ProbeBake, ProbeInsideAClosedBoxIsInvalid) {
  for (bool doubleSided : {false, true}) {
    Scene s;
    const int m = addMaterial(s, glm::vec3(0.5f));
    s.materials[size_t(m)].doubleSided = doubleSided;
    addBox(s, glm::vec3(-1.0f), glm::vec3(1.0f), /*inward=*/false, m);
    s.sky.type = SkyType::Constant;
    s.sky.radiance = glm::vec3(1.0f);
    // x = -0.5, 0.5 inside the solid; 1.5, 2.5, 3.5 outside.
    s.probeVolumes.push_back({glm::vec3(-0.5f, 0.0f, 0.0f), glm::vec3(3.5f, 0.0f, 0.0f), 1.0f});
    auto capture = captureOf(s);
    ASSERT_TRUE(capture);
    ProbeBakeOptions po;
    po.cubeResolution = 8;
    po.maxPushOut = 0.0f;  // where they are: the validity test alone
    auto bake = bakeProbes(s, *capture, skyOnly(s), {}, po);
    ASSERT_TRUE(bake.ok()) << bake.message();
    const BakedProbeGrid& g = bake->grids[0];
    ASSERT_EQ(g.layout.counts, glm::ivec3(5, 1, 1));
    const std::vector<uint8_t> want = doubleSided ? std::vector<uint8_t>{1, 1, 1, 1, 1}
                                                  : std::vector<uint8_t>{0, 0, 1, 1, 1};
    EXPECT_EQ(g.valid, want) << "double-sided " << doubleSided;
    EXPECT_EQ(bake->movedProbes, 0u);
    if (!doubleSided) {
      EXPECT_EQ(bake->invalidProbes, 2u);
      EXPECT_NEAR(g.backFaceShare[0], 1.0f, 1e-4f);
      EXPECT_EQ(g.backFaceShare[4], 0.0f);
      // Encoded: inside probes carry the flag and their nearest valid probe's values.
      ProbeEncodeStats st;
      const glim::format::ProbeGrid enc = makeProbeGrid(g, &st);
      EXPECT_EQ(st.filled, 2u);
      EXPECT_FALSE(glim::math::probeValid(enc.probes[0]));
      EXPECT_EQ(enc.probes[0].shLuma[0], enc.probes[2].shLuma[0]);
      EXPECT_TRUE(glim::math::probeValid(enc.probes[2]));
    }
  }
}

TEST(ProbeBake, ProbesInsideGeometryArePushedOutBeforeTheyAreDeclaredInvalid) {
  // The same solid box, probes 1 m apart: x = -0.5 and 0.5 lie half a metre inside it. The
  // push-out reaches 0.3, 0.6, 0.9 of the spacing: 0.6 m along -x / +x leaves the box.
  Scene s;
  const int m = addMaterial(s, glm::vec3(0.5f));
  addBox(s, glm::vec3(-1.0f), glm::vec3(1.0f), /*inward=*/false, m);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.0f);
  s.probeVolumes.push_back({glm::vec3(-0.5f, 0.0f, 0.0f), glm::vec3(3.5f, 0.0f, 0.0f), 1.0f});
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  ProbeBakeOptions po;
  po.cubeResolution = 8;
  auto bake = bakeProbes(s, *capture, skyOnly(s), {}, po);
  ASSERT_TRUE(bake.ok()) << bake.message();
  const BakedProbeGrid& g = bake->grids[0];
  EXPECT_EQ(g.valid, (std::vector<uint8_t>{1, 1, 1, 1, 1}));
  EXPECT_EQ(bake->movedProbes, 2u);
  EXPECT_EQ(bake->invalidProbes, 0u);
  EXPECT_NEAR(g.offset[0].x, -0.6f, 1e-5f) << "straight out of the nearest face";
  EXPECT_NEAR(g.offset[1].x, 0.6f, 1e-5f);
  EXPECT_EQ(g.offset[2], glm::vec3(0.0f)) << "valid probes stay where they are";
  EXPECT_LE(g.backFaceShare[0], po.maxBackFaceShare);
  // Captured outside the box: they see the sky over half the sphere, like their neighbours.
  EXPECT_GT(g.sh[0].c[0].x, 0.3f * g.sh[4].c[0].x);
  bool noted = false;
  for (const std::string& n : bake->notes) noted |= n.find("2 of 5 pushed out of geometry") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(ProbeGrid, DefaultSpacingComesFromTheContentsSizeAndTheBudget) {
  Bounds room;
  room.extend(glm::vec3(0.0f));
  room.extend(glm::vec3(2.0f));
  // floor(2/s) + 2 probes per axis: at most 8 for 512 probes, s just above 2/6 ...
  const float s = autoProbeSpacing(room, 512, 0.25f);
  EXPECT_GT(s, 2.0f / 7.0f);
  EXPECT_LT(s, 2.0f / 6.0f);
  const glm::vec3 margin(s * 0.5f);
  const ProbeGridLayout g = layoutProbeGrid(room.min - margin, room.max + margin, s, 262144);
  EXPECT_EQ(g.counts, glm::ivec3(8)) << "the budget, exactly (8³ = 512)";
  // ... and never below the minimum: 10³ probes at 0.25 m for a budget of 4096.
  EXPECT_EQ(autoProbeSpacing(room, 4096, 0.25f), 0.25f);
  // A 40 m courtyard 8 m high: the smallest spacing within 4096 probes.
  Bounds court;
  court.extend(glm::vec3(-20.0f, 0.0f, -20.0f));
  court.extend(glm::vec3(20.0f, 8.0f, 20.0f));
  const float c = autoProbeSpacing(court, 4096, 0.25f);
  auto count = [&](float sp) {
    const glm::vec3 mg(sp * 0.5f);
    return layoutProbeGrid(court.min - mg, court.max + mg, sp, 262144).probeCount();
  };
  EXPECT_LE(count(c), 4096u);
  EXPECT_GT(count(c * 0.98f), 4096u) << "not much coarser than it needs to be: " << c;
  // Through placeProbeGrids: defaultSpacing 0 asks for it.
  Scene sc;
  addBox(sc, glm::vec3(0.0f), glm::vec3(2.0f), false, addMaterial(sc, glm::vec3(0.5f)));
  sc.instances.back().lightmapped = false;
  ProbePlacementOptions o;
  o.defaultSpacing = 0.0f;
  auto p = placeProbeGrids(sc, o);
  ASSERT_TRUE(p.ok()) << p.message();
  ASSERT_EQ(p->grids.size(), 1u);
  EXPECT_FLOAT_EQ(p->grids[0].spacing.x, 0.25f);
  EXPECT_EQ(p->grids[0].probeCount(), 1000u);
  o.probeBudget = 27;
  p = placeProbeGrids(sc, o);
  ASSERT_TRUE(p.ok());
  EXPECT_LE(p->grids[0].probeCount(), 27u);
}

TEST(ProbeBake, ASmallClosedRoomGetsValidProbes) {
  // A closed 2 m room (walls, floor and ceiling facing in, lightmapped) with three probe-lit
  // objects standing on its floor: the default volume around them, spaced by their size.
  Scene s;
  const int m = addMaterial(s, glm::vec3(0.7f));
  addBox(s, glm::vec3(0.0f), glm::vec3(2.0f), /*inward=*/true, m);
  const glm::vec3 lo[3] = {{0.2f, 0.0f, 0.2f}, {1.3f, 0.0f, 0.3f}, {0.5f, 0.0f, 1.4f}};
  const glm::vec3 hi[3] = {{0.7f, 0.6f, 0.7f}, {1.8f, 0.4f, 0.7f}, {0.9f, 1.2f, 1.8f}};
  for (int k = 0; k < 3; ++k) {
    addBox(s, lo[k], hi[k], /*inward=*/false, m);
    s.instances.back().lightmapped = false;  // probe-lit
  }
  PunctualLight lamp;
  lamp.type = PunctualType::Point;
  lamp.position = glm::vec3(1.0f, 1.9f, 1.0f);
  s.lights.push_back(lamp);
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  ProbeBakeOptions po;
  po.cubeResolution = 4;
  po.placement.defaultSpacing = 0.0f;  // the bake's default: from the content's size
  RadianceFn grey = [](const SurfaceHit& hit, const glm::vec3&) {
    return hit.kind == SurfaceHit::Kind::Mesh ? glm::vec3(0.5f) : glm::vec3(0.0f);
  };
  auto bake = bakeProbes(s, *capture, grey, {}, po);
  ASSERT_TRUE(bake.ok()) << bake.message();
  ASSERT_EQ(bake->grids.size(), 1u);
  const BakedProbeGrid& g = bake->grids[0];
  EXPECT_LT(g.layout.spacing.x, 0.5f);
  EXPECT_GE(g.layout.probeCount(), 64u);
  const size_t valid = bake->probes - bake->invalidProbes;
  EXPECT_GE(double(valid), 0.9 * double(bake->probes))
      << valid << " of " << bake->probes << " valid, " << bake->movedProbes << " pushed out";
  // Without the push-out the layer under the floor and the probes inside the objects are lost.
  po.maxPushOut = 0.0f;
  auto stay = bakeProbes(s, *capture, grey, {}, po);
  ASSERT_TRUE(stay.ok());
  EXPECT_GT(stay->invalidProbes, bake->invalidProbes);
  std::printf("closed 2 m room: %zu probes at %.3g m, %zu valid (%zu pushed out); without the push-out %zu valid\n",
              bake->probes, double(g.layout.spacing.x), valid, bake->movedProbes, stay->probes - stay->invalidProbes);
  // Every moved probe was captured inside the room.
  for (size_t i = 0; i < g.layout.probeCount(); ++i) {
    const glm::vec3 at = g.layout.position(i) + g.offset[i];
    if (!g.valid[i]) continue;
    EXPECT_TRUE(at.x > 0.0f && at.y > 0.0f && at.z > 0.0f && at.x < 2.0f && at.y < 2.0f && at.z < 2.0f)
        << "probe " << i << " at " << at.x << ", " << at.y << ", " << at.z;
  }
}

TEST(ProbeBake, SunVisibilityByRayOrByTheCallersTest) {
  Scene s;
  const int m = addMaterial(s, glm::vec3(0.5f));
  addBox(s, glm::vec3(-10.0f, 5.0f, -10.0f), glm::vec3(0.0f, 6.0f, 10.0f), false, m);  // a roof over x < 0
  glim::cook::PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  s.lights.push_back(sun);
  s.probeVolumes.push_back({glm::vec3(-3.0f, 1.0f, 0.0f), glm::vec3(3.0f, 1.0f, 0.0f), 2.0f});
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  ProbeBakeOptions po;
  po.cubeResolution = 4;
  auto byRay = bakeProbes(s, *capture, skyOnly(s), {}, po);
  ASSERT_TRUE(byRay.ok());
  EXPECT_EQ(byRay->grids[0].shadow, (std::vector<float>{0.0f, 0.0f, 1.0f, 1.0f}));
  EXPECT_EQ(byRay->shadowedProbes, 2u);
  std::vector<glm::vec3> asked;
  auto byCallback = bakeProbes(s, *capture, skyOnly(s), [&](const glm::vec3& p) {
    asked.push_back(p);
    return p.x > 2.0f ? std::nanf("") : p.x > 0.0f ? 0.25f : 2.0f;
  }, po);
  ASSERT_TRUE(byCallback.ok());
  EXPECT_EQ(byCallback->grids[0].shadow, (std::vector<float>{1.0f, 1.0f, 0.25f, 1.0f}));
  ASSERT_EQ(asked.size(), 4u);
  EXPECT_EQ(asked[3], glm::vec3(3.0f, 1.0f, 0.0f));
}

TEST(ProbeBake, BitIdenticalWhateverTheThreadCount) {
  Scene s;
  const int m = addMaterial(s, glm::vec3(0.6f, 0.4f, 0.3f));
  addGround(s, 20.0f, m);
  addBox(s, glm::vec3(-2.0f, 0.0f, -2.0f), glm::vec3(2.0f, 3.0f, 2.0f), false, m);
  s.sky.type = SkyType::Gradient;
  s.sky.zenith = glm::vec3(0.3f, 0.5f, 1.0f);
  s.sky.horizon = glm::vec3(1.0f);
  s.sky.ground = glm::vec3(0.2f);
  glim::cook::PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(1.0f, -2.0f, 0.5f));
  s.lights.push_back(sun);
  s.probeVolumes.push_back({glm::vec3(-7.0f, 0.5f, -7.0f), glm::vec3(7.0f, 4.5f, 7.0f), 2.0f});  // 8 x 3 x 8
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  ProbeBakeOptions po;
  po.cubeResolution = 8;
  po.jitter = true;
  po.threads = 1;
  auto one = bakeProbes(s, *capture, skyOnly(s), {}, po);
  po.threads = 2;
  auto two = bakeProbes(s, *capture, skyOnly(s), {}, po);
  ASSERT_TRUE(one.ok() && two.ok());
  ASSERT_EQ(one->probes, 192u);
  EXPECT_GT(one->movedProbes, 0u);  // the box swallows some; they are pushed out of it
  EXPECT_EQ(one->movedProbes, two->movedProbes);
  EXPECT_GT(one->shadowedProbes, 0u);
  const BakedProbeGrid &a = one->grids[0], &b = two->grids[0];
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.shadow, b.shadow);
  EXPECT_EQ(a.backFaceShare, b.backFaceShare);
  EXPECT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.sh.size(), b.sh.size());
  EXPECT_EQ(0, std::memcmp(a.sh.data(), b.sh.data(), a.sh.size() * sizeof(a.sh[0])));
  EXPECT_EQ(makeProbeGrids(*one), makeProbeGrids(*two));
}

TEST(ProbeBake, OptionErrorsNameTheScene) {
  Scene s;
  s.sourcePath = "/levels/court.gltf";
  s.probeVolumes.push_back({glm::vec3(0.0f), glm::vec3(1.0f), 1.0f});
  auto capture = captureOf(s);
  ASSERT_TRUE(capture);
  ProbeBakeOptions po;
  po.cubeResolution = 0;
  auto r = bakeProbes(s, *capture, skyOnly(s), {}, po);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message().rfind("court.gltf: ", 0), 0u) << r.message();
  EXPECT_FALSE(bakeProbes(s, *capture, RadianceFn{}, {}, {}).ok());
}

TEST(ProbesCsv, OneRowPerProbeWithPositionValidityShadowAndSh) {
  ProbeBake bake;
  BakedProbeGrid g;
  g.layout.origin = glm::vec3(1.0f, 2.0f, 3.0f);
  g.layout.spacing = glm::vec3(0.5f);
  g.layout.counts = {2, 1, 2};
  for (int i = 0; i < 4; ++i) {
    glim::math::Sh1Rgb sh;
    for (int k = 0; k < 4; ++k) sh.c[size_t(k)] = glm::vec3(float(i), float(k), 0.125f);
    g.sh.push_back(sh);
    g.valid.push_back(i == 2 ? 0 : 1);
    g.shadow.push_back(i == 1 ? 0.0f : 1.0f);
    g.backFaceShare.push_back(i == 2 ? 0.5f : 0.0f);
  }
  bake.grids = {g, g};
  const std::string path = (std::filesystem::temp_directory_path() / "glim_test_probes.csv").string();
  ASSERT_TRUE(writeProbesCsv(path, bake).ok());
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(f, line)) lines.push_back(line);
  std::filesystem::remove(path);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0].rfind("index,x,y,z,valid,shadow,L0.r,L0.g,L0.b,L1.r", 0), 0u) << lines[0];
  EXPECT_EQ(lines[3], "2,1,2,3.5,0,1,2,0,0.125,2,1,0.125,2,2,0.125,2,3,0.125,0,0.5");
  EXPECT_EQ(lines[6].rfind("5,1.5,2,3,1,0,", 0), 0u) << lines[6];  // second grid continues the index
  auto bad = writeProbesCsv("/nonexistent-dir/probes.csv", bake);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("/nonexistent-dir/probes.csv"), std::string::npos);
}

}  // namespace
