// Texel rasterisation, conservative border texels, back-face invalidation, dilation, and the
// stage's bytes for one thread and three.
#include <gtest/gtest.h>

#include <cstring>

#include "cooker/capture/embree_capture.h"
#include "cooker/texels/texels.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace glim::cook;
using glim::test::addSolidBox;

void addQuad(Scene& s, float w, float h, glm::vec3 at, std::vector<glm::vec2> uv1 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
  Primitive p;
  p.positions = {{0, 0, 0}, {w, 0, 0}, {w, 0, h}, {0, 0, h}};
  p.normals.assign(4, {0, 1, 0});
  p.uv1 = std::move(uv1);
  p.indices = {0, 2, 1, 0, 3, 2};
  Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.transform[3] = glm::vec4(at, 1.0f);
  inst.lightmapped = true;
  s.instances.push_back(inst);
}


TEST(Texels, AQuadFillsItsRectangleWithExactPositions) {
  Scene s;
  addQuad(s, 8, 8, {10, 1, 0});
  AtlasOptions o;
  o.texelsPerMeter = 2;  // 16 × 16 texels
  auto atlas = packAtlas(s, o);
  ASSERT_TRUE(atlas.ok());
  TexelSet set = rasterizeTexels(s, *atlas);
  const AtlasEntry& e = atlas->entries[0];
  ASSERT_EQ(e.width, 16);
  TexelStats st = set.stats();
  EXPECT_EQ(st.covered, 256u);
  EXPECT_EQ(st.conservative, 0u) << "a chart that fills its rectangle has no partial texels";
  const TexelPage& page = set.pages[0];
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const LightmapTexel& t = page.texels[size_t(e.y + j) * size_t(page.size) + size_t(e.x + i)];
      ASSERT_EQ(t.state, TexelState::Covered);
      EXPECT_NEAR(t.position.x, 10.0f + (i + 0.5f) * 0.5f, 1e-4f);
      EXPECT_NEAR(t.position.y, 1.0f, 1e-5f);
      EXPECT_NEAR(t.position.z, (j + 0.5f) * 0.5f, 1e-4f);
      EXPECT_NEAR(t.normal.y, 1.0f, 1e-6f);
      EXPECT_NEAR(t.geometricNormal.y, 1.0f, 1e-6f);
    }
}

TEST(Texels, BorderTexelsGetTheNearestPointOnTheTriangle) {
  Scene s;
  // A diagonal chart: the triangle covers half of the UV square, so texels along the
  // hypotenuse overlap it with their centres outside.
  Primitive p;
  p.positions = {{0, 0, 0}, {4, 0, 0}, {0, 0, 4}};
  p.uv1 = {{0, 0}, {1, 0}, {0, 1}};
  p.indices = {0, 2, 1};
  Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = 0;
  inst.lightmapped = true;
  s.instances.push_back(inst);
  AtlasOptions o;
  o.texelsPerMeter = 4;
  auto atlas = packAtlas(s, o);
  ASSERT_TRUE(atlas.ok());
  TexelSet set = rasterizeTexels(s, *atlas);
  TexelStats st = set.stats();
  EXPECT_GT(st.conservative, 0u);
  EXPECT_GT(st.covered, st.conservative);
  for (const LightmapTexel& t : set.pages[0].texels) {
    if (t.state != TexelState::Conservative) continue;
    // On the triangle: x, z >= 0 and x + z <= 4 (within float rounding).
    EXPECT_GE(t.position.x, -1e-4f);
    EXPECT_GE(t.position.z, -1e-4f);
    EXPECT_LE(t.position.x + t.position.z, 4.0f + 1e-4f);
  }
}

TEST(Texels, TwoInstancesNeverShareATexel) {
  Scene s;
  addQuad(s, 3, 5, {0, 0, 0});
  addQuad(s, 4, 4, {10, 0, 0});
  auto atlas = packAtlas(s, {});
  ASSERT_TRUE(atlas.ok());
  TexelSet set = rasterizeTexels(s, *atlas);
  for (const AtlasEntry& e : atlas->entries)
    for (int y = 0; y < set.pages[0].size; ++y)
      for (int x = 0; x < set.pages[0].size; ++x) {
        const LightmapTexel& t = set.pages[size_t(e.page)].texels[size_t(y) * size_t(set.pages[0].size) + size_t(x)];
        bool insideRect = x >= e.x && x < e.x + e.width && y >= e.y && y < e.y + e.height;
        if (t.instance == e.instance) {
          EXPECT_TRUE(insideRect);
        }
      }
}

TEST(Texels, TexelsUnderSolidGeometryAreInvalidAndDilationFillsThem) {
  Scene s;
  addQuad(s, 8, 8, {0, 0, 0});
  addSolidBox(s, {2, -1, 2}, {4, 2, 4});  // a block standing through the floor
  AtlasOptions o;
  o.texelsPerMeter = 4;
  auto atlas = packAtlas(s, o);
  ASSERT_TRUE(atlas.ok());
  TexelSet set = rasterizeTexels(s, *atlas);
  auto capture = makeEmbreeCapture(s);
  ASSERT_TRUE(capture.ok());
  size_t marked = invalidateBackFacingTexels(set, **capture, {});
  // The block covers 2×2 m = 64 texels at 4 texels/m.
  EXPECT_EQ(marked, 64u);
  for (const LightmapTexel& t : set.pages[0].texels) {
    if (t.instance < 0) continue;
    bool under = t.position.x > 2 && t.position.x < 4 && t.position.z > 2 && t.position.z < 4;
    EXPECT_EQ(t.state == TexelState::Invalid, under) << t.position.x << "," << t.position.z;
  }
  // Dilation: a value field of 1 on valid texels spreads into the invalid ones.
  const int size = set.pages[0].size;
  std::vector<glm::vec3> value(set.pages[0].texels.size(), glm::vec3(0.0f));
  std::vector<uint8_t> valid(value.size(), 0);
  for (size_t i = 0; i < value.size(); ++i)
    if (set.pages[0].texels[i].valid()) {
      value[i] = glm::vec3(1.0f);
      valid[i] = 1;
    }
  dilate(value, valid, size, 8);
  for (size_t i = 0; i < value.size(); ++i)
    if (set.pages[0].texels[i].state == TexelState::Invalid) {
      EXPECT_EQ(valid[i], 1);
      EXPECT_NEAR(value[i].x, 1.0f, 1e-6f);
    }
}

// The texel stage on one thread and on three: the back-face pass (a capture over many 64-point
// chunks) marks the same texels, and dilation over a page of several 64-row chunks, seeded
// with values of every magnitude and many holes, writes the same bytes.
TEST(Texels, BackFacesAndDilationGiveTheSameBytesOnOneAndThreeThreads) {
  Scene s;
  addQuad(s, 56, 56, {0, 0, 0});
  addSolidBox(s, {10, -1, 10}, {30, 2, 14});
  addSolidBox(s, {40, -1, 5}, {42, 2, 50});
  AtlasOptions o;
  o.texelsPerMeter = 4;
  auto atlas = packAtlas(s, o);
  ASSERT_TRUE(atlas.ok());
  auto capture = makeEmbreeCapture(s);
  ASSERT_TRUE(capture.ok());
  struct Run {
    size_t marked = 0;
    std::vector<uint8_t> states;
    std::vector<glm::vec3> value;
    std::vector<uint8_t> valid;
  };
  int size = 0;
  auto run = [&](int threads) {
    Run r;
    TexelSet set = rasterizeTexels(s, *atlas);
    BackFaceOptions bo;
    bo.cubeResolution = 4;
    bo.threads = threads;
    r.marked = invalidateBackFacingTexels(set, **capture, bo);
    const TexelPage& page = set.pages[0];
    size = page.size;
    for (const LightmapTexel& t : page.texels) r.states.push_back(uint8_t(t.state));
    r.value.assign(page.texels.size(), glm::vec3(0.0f));
    r.valid.assign(page.texels.size(), 0);
    uint32_t h = 1u;
    for (size_t i = 0; i < page.texels.size(); ++i) {
      h = h * 747796405u + 2891336453u;
      if (!page.texels[i].valid() || h % 7 == 0) continue;  // holes besides the invalid texels
      r.value[i] = glm::vec3(float(h >> 8) * 1e-3f, float(h % 1000) * 1e3f, 1.0f / float(1 + (h >> 20)));
      r.valid[i] = 1;
    }
    dilate(r.value, r.valid, page.size, 6, threads);
    return r;
  };
  const Run a = run(1), b = run(3);
  ASSERT_GE(size, 3 * 64) << "the page must span several dilation chunks";
  EXPECT_GT(a.marked, 0u);
  EXPECT_EQ(a.marked, b.marked);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.valid, b.valid);
  ASSERT_EQ(a.value.size(), b.value.size());
  EXPECT_EQ(std::memcmp(a.value.data(), b.value.data(), a.value.size() * sizeof(glm::vec3)), 0);
}

}  // namespace
