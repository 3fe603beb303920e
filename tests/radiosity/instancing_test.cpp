// Radiosity over Embree instances (EmbreeSceneOptions::instancing): a mesh placed several times
// is traced as one sub-scene, and every hit must read the lighting of the instance it hit.
// Against the flattened scene (every instance's triangles in world space) and against the
// analytic answers of the white furnace and of closed rooms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/lightmap_bake.h"
#include "tests/support/scene_builders.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/math/color.h"

namespace {

using namespace glim::cook;
using glim::test::addBox;
using glim::test::addGround;
using glim::test::addMaterial;
constexpr double kPi = 3.14159265358979323846;

using Baked = glim::test::BakedLightmap;

Baked bake(const Scene& s, float texelsPerMeter, const RadiosityOptions& ro, bool instancing) {
  EmbreeSceneOptions eo;
  eo.instancing = instancing;
  eo.instancingMinTriangles = 0;  // these meshes are small: instance them all the same
  return glim::test::bakeLightmapOf(s, texelsPerMeter, ro, eo);
}

// Places the mesh of instance `of` again under `transform`; returns the new instance's index.
int place(Scene& s, int of, const glm::mat4& transform) {
  Instance inst = s.instances[size_t(of)];
  inst.transform = transform;
  s.instances.push_back(inst);
  return int(s.instances.size() - 1);
}

// A ground and one box mesh placed four times (as is, moved, turned, stretched), clear of the
// ground, under a gradient sky and a sun: every placement lit differently.
Scene repeatedBoxes() {
  Scene s;
  const int grey = addMaterial(s, glm::vec3(0.7f, 0.6f, 0.5f));
  addGround(s, 6.0f, grey);
  addBox(s, {-0.5f, 0.05f, -0.5f}, {0.5f, 1.05f, 0.5f}, /*inward=*/false, grey);
  place(s, 1, glm::translate(glm::mat4(1.0f), glm::vec3(1.37f, 0.0f, 0.29f)));
  place(s, 1, glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-1.21f, 0.0f, 1.13f)), 0.6f, glm::vec3(0, 1, 0)));
  place(s, 1, glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.31f, 0.0f, -1.73f)), glm::vec3(1.6f, 0.7f, 1.1f)));
  s.sky.type = SkyType::Gradient;
  s.sky.zenith = {0.3f, 0.5f, 1.0f};
  s.sky.horizon = {0.8f, 0.8f, 0.9f};
  s.sky.ground = {0.2f, 0.2f, 0.2f};
  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
  return s;
}

TEST(Instancing, RepeatedBoxesBakeTheFlattenedLightmapWithinFloatRounding) {
  const Scene s = repeatedBoxes();
  RadiosityOptions ro;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.cubeResolution = 12;
  ro.bounces = 3;
  ro.threads = 2;
  const Baked a = bake(s, 8.0f, ro, true), b = bake(s, 8.0f, ro, false);
  // The same texels: rasterised from the scene alone, validity from the back-face capture.
  ASSERT_EQ(a.texels.pages.size(), b.texels.pages.size());
  size_t texels = 0, boxTexels = 0;
  for (size_t pg = 0; pg < a.texels.pages.size(); ++pg)
    for (size_t i = 0; i < a.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel &x = a.texels.pages[pg].texels[i], &y = b.texels.pages[pg].texels[i];
      ASSERT_EQ(int(x.state), int(y.state)) << "texel " << i;
      ASSERT_EQ(x.instance, y.instance);
      ASSERT_EQ(x.position, y.position);
      texels += x.valid();
      boxTexels += x.valid() && x.instance > 0;
    }
  EXPECT_GT(boxTexels, 400u);
  EXPECT_EQ(a.lighting.rays, b.lighting.rays);
  // The lighting: a ray taken into an instance's object space moves by float rounding (the
  // transforms here are not exact in float), which moves its hit point, and so its bilinear
  // lookup, by as much; a ray that grazes an edge may hit in one scene and miss in the other.
  // Measured: 320 of 11,064 texels differ, the worst by 2e-7 of the brightest texel, the
  // lightmap's total by 1e-10 of itself. Bounds: 1e-5 and 1e-8.
  double maxLuma = 0.0, worst = 0.0, sumA = 0.0, sumB = 0.0;
  for (size_t pg = 0; pg < a.irradiance.size(); ++pg)
    for (size_t i = 0; i < a.irradiance[pg].size(); ++i) {
      if (!a.texels.pages[pg].texels[i].valid()) continue;
      const double la = glim::math::luma(a.irradiance[pg][i]), lb = glim::math::luma(b.irradiance[pg][i]);
      maxLuma = std::max(maxLuma, la);
      worst = std::max(worst, std::abs(la - lb));
      sumA += la;
      sumB += lb;
    }
  EXPECT_GT(texels, 5000u);
  EXPECT_LT(worst, 1e-5 * maxLuma);
  EXPECT_LT(std::abs(sumA - sumB), 1e-8 * sumB);
}

// A quarter turn about y followed by a move along x, entries exactly 0, ±1 and the move.
glm::mat4 quarterTurnAndMove(float x) {
  glm::mat4 m(0.0f);
  m[0] = {0, 0, -1, 0};
  m[1] = {0, 1, 0, 0};
  m[2] = {1, 0, 0, 0};
  m[3] = {x, 0, 0, 1};
  return m;
}

TEST(Instancing, WhiteFurnaceInInstancedBoxes) {
  // Three placements of one closed, inward box that emits Le and reflects a: as is, turned and
  // moved, stretched and moved. Each sees Le/(1−a) — its own walls through its own instance.
  // The transforms are exact in float (0, ±1, 2, 0.5 and moves by 4 and 8 metres): where a
  // texel lies on the plane of the wall beside it (at the box's edges), a ray along that plane
  // is a tie that float rounding decides, and an inexact transform rounds it one way in one
  // scene and the other way in the other; here the two scenes must agree bit for bit (checked
  // at a = 0.5).
  for (float a : {0.5f, 0.8f}) {
    Scene s;
    const float Le = 0.7f;
    addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMaterial(s, glm::vec3(a), glm::vec3(Le)));
    place(s, 0, quarterTurnAndMove(4.0f));
    place(s, 0, glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-8.0f, 0.0f, 0.0f)), glm::vec3(2.0f, 0.5f, 1.0f)));
    RadiosityOptions ro;
    ro.cubeResolution = 16;
    const Baked b = bake(s, 4.0f, ro, true), flat = a == 0.5f ? bake(s, 4.0f, ro, false) : Baked{};
    const bool compare = !flat.texels.pages.empty();
    ASSERT_GT(b.lighting.passes.size(), 3u);
    const double want = kPi * Le / (1.0 - a);
    size_t checked = 0;
    std::vector<size_t> perInstance(3, 0);
    for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
      for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
        const LightmapTexel& t = b.texels.pages[pg].texels[i];
        if (compare) {
          ASSERT_EQ(int(t.state), int(flat.texels.pages[pg].texels[i].state));
        }
        if (!t.valid()) continue;
        ASSERT_NEAR(b.irradiance[pg][i].g, want, 0.01 * want) << "a=" << a << " instance " << t.instance << " texel " << i;
        if (compare) {
          ASSERT_EQ(b.irradiance[pg][i], flat.irradiance[pg][i]) << "a=" << a << " instance " << t.instance << " texel " << i;
        }
        ++checked;
        ++perInstance[size_t(t.instance)];
      }
    EXPECT_EQ(checked, b.texels.stats().valid());
    for (size_t n : perInstance) EXPECT_GT(n, 100u);
  }
}

TEST(Instancing, InstancedClosedRoomsBesideASunlitExteriorStayDark) {
  Scene s;
  const int grey = addMaterial(s, glm::vec3(0.6f));
  addGround(s, 10.0f, grey);
  // A walled room (outer faces outward, inner inward, 0.2 m thick), placed three times.
  const glm::vec3 lo(-2, 0.01f, -2), hi(2, 3, 2);
  addBox(s, lo, hi, /*inward=*/false, grey);
  addBox(s, lo + glm::vec3(0.2f), hi - glm::vec3(0.2f), /*inward=*/true, grey);
  const glm::mat4 moves[] = {glm::translate(glm::mat4(1.0f), glm::vec3(4.6f, 0.0f, 0.3f)),
                             glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-5.4f, 0.0f, 2.1f)), 0.4f, glm::vec3(0, 1, 0))};
  std::vector<int> inner = {2};
  for (const glm::mat4& m : moves) {
    place(s, 1, m);
    inner.push_back(place(s, 2, m));
  }
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.0f);
  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  sun.intensity = 5.0f;
  s.lights.push_back(sun);
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  ro.bounces = 3;
  const Baked b = bake(s, 2.0f, ro, true);
  double inside = 0.0, outside = 0.0;
  size_t innerTexels = 0;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = b.texels.pages[pg].texels[i];
      if (!t.valid()) continue;
      const double e = glim::math::luma(b.irradiance[pg][i]);
      if (std::find(inner.begin(), inner.end(), t.instance) != inner.end()) {
        inside = std::max(inside, e);
        ++innerTexels;
      }
      if (t.instance == 0) outside = std::max(outside, e);  // the ground
    }
  EXPECT_GT(innerTexels, 300u);
  EXPECT_GT(outside, 3.0);
  // As ClosedRoomBesideASunlitExteriorStaysDark (test_radiosity.cpp): any light inside is a leak.
  EXPECT_LT(inside, 1e-4 * outside);
}

}  // namespace
