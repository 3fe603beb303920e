// Atlas packing: sizes from area × density, no overlaps, padding, pages, bad options.
#include <gtest/gtest.h>

#include <random>

#include "cooker/atlas/atlas.h"
#include "cooker/atlas/rect_packer.h"

namespace {

using namespace glim::cook;

bool overlap(int ax, int ay, int aw, int ah, int bx, int by, int bw, int bh) {
  return ax < bx + bw && bx < ax + aw && ay < by + bh && by < ay + ah;
}

TEST(MaxRects, PlacesWithoutOverlapInsideTheBin) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> side(1, 40);
  MaxRectsBin bin(256, 256);
  std::vector<PackedRect> placed;
  for (int i = 0; i < 400; ++i) {
    auto r = bin.insert(side(rng), side(rng));
    if (!r) continue;
    EXPECT_GE(r->x, 0);
    EXPECT_GE(r->y, 0);
    EXPECT_LE(r->x + r->width, 256);
    EXPECT_LE(r->y + r->height, 256);
    for (const auto& p : placed) ASSERT_FALSE(overlap(r->x, r->y, r->width, r->height, p.x, p.y, p.width, p.height));
    placed.push_back(*r);
  }
  EXPECT_GT(bin.usedArea(), 0.75 * 256 * 256) << "MaxRects should fill most of the bin";
  EXPECT_FALSE(bin.insert(257, 1).has_value());
  EXPECT_FALSE(bin.insert(0, 5).has_value());
}

// A w×h metre quad in the XZ plane with uv1 over [0,1]², placed at x offset.
void addQuad(Scene& s, float w, float h, float x, bool lightmapped = true, float uvScale = 1.0f) {
  Primitive p;
  p.positions = {{x, 0, 0}, {x + w, 0, 0}, {x + w, 0, h}, {x, 0, h}};
  p.uv1 = {{0, 0}, {uvScale, 0}, {uvScale, uvScale}, {0, uvScale}};
  p.indices = {0, 2, 1, 0, 3, 2};
  Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = lightmapped;
  s.instances.push_back(inst);
}

TEST(Atlas, RectanglesFollowAreaTimesDensity) {
  Scene s;
  addQuad(s, 10, 10, 0);
  addQuad(s, 2, 8, 20);
  addQuad(s, 1, 1, 40, /*lightmapped=*/false);
  AtlasOptions o;
  o.texelsPerMeter = 4;
  auto r = packAtlas(s, o);
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->entries.size(), 2u);
  EXPECT_EQ(r->entryOfInstance[2], -1);
  const AtlasEntry& a = r->entries[size_t(r->entryOfInstance[0])];
  const AtlasEntry& b = r->entries[size_t(r->entryOfInstance[1])];
  EXPECT_EQ(a.width, 40);
  EXPECT_EQ(a.height, 40);
  // 2×8 m on a square UV: 16 m² × 16 texels/m² = 256 texels, on a square rectangle.
  EXPECT_EQ(b.width, 16);
  EXPECT_EQ(b.height, 16);
  EXPECT_EQ(r->pageCount, 1);
  EXPECT_GT(r->occupancy, 0.3);
  EXPECT_LE(r->occupancy, 1.0);
}

TEST(Atlas, ScaleOffsetMapsTheUvBoundsOntoTheRectangle) {
  Scene s;
  addQuad(s, 3, 3, 0, true, 0.5f);  // uv1 in [0, 0.5]²
  addQuad(s, 5, 2, 10);
  auto r = packAtlas(s, {});
  ASSERT_TRUE(r.ok());
  for (const AtlasEntry& e : r->entries) {
    const Primitive& p = s.meshes[size_t(s.instances[size_t(e.instance)].mesh)].primitives[0];
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const glm::vec2& uv : p.uv1) {
      glm::vec2 t = (uv * e.scale + e.offset) * float(r->pageSize);
      lo = glm::min(lo, t);
      hi = glm::max(hi, t);
    }
    EXPECT_NEAR(lo.x, float(e.x), 1e-3f);
    EXPECT_NEAR(lo.y, float(e.y), 1e-3f);
    EXPECT_NEAR(hi.x, float(e.x + e.width), 1e-3f);
    EXPECT_NEAR(hi.y, float(e.y + e.height), 1e-3f);
  }
}

TEST(Atlas, NoOverlapAndAtLeastThePaddingBetweenContents) {
  Scene s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> size(0.5f, 12.0f);
  for (int i = 0; i < 60; ++i) addQuad(s, size(rng), size(rng), float(i) * 20.0f);
  AtlasOptions o;
  o.padding = 2;
  o.maxPageSize = 128;  // forces several pages
  auto r = packAtlas(s, o);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r->pageCount, 1);
  EXPECT_EQ(r->pageSize, 128);
  for (size_t i = 0; i < r->entries.size(); ++i) {
    const AtlasEntry& a = r->entries[i];
    EXPECT_GE(a.x, 1);
    EXPECT_GE(a.y, 1);
    EXPECT_LE(a.x + a.width, 127);
    EXPECT_LE(a.y + a.height, 127);
    for (size_t j = 0; j < i; ++j) {
      const AtlasEntry& b = r->entries[j];
      if (a.page != b.page) continue;
      // Grown by the padding, a must still not overlap b.
      ASSERT_FALSE(overlap(a.x - o.padding, a.y - o.padding, a.width + 2 * o.padding, a.height + 2 * o.padding,
                           b.x, b.y, b.width, b.height))
          << i << " vs " << j;
    }
  }
  // Deterministic.
  auto again = packAtlas(s, o);
  for (size_t i = 0; i < r->entries.size(); ++i) {
    EXPECT_EQ(again->entries[i].x, r->entries[i].x);
    EXPECT_EQ(again->entries[i].page, r->entries[i].page);
  }
}

TEST(Atlas, OversizedInstanceShrinksWithAWarningAndDegenerateOnesAreProbeLit) {
  Scene s;
  addQuad(s, 1000, 1000, 0);
  addQuad(s, 1, 1, 2000, true, 0.0f);  // all uv1 at the origin
  AtlasOptions o;
  o.maxPageSize = 512;
  auto r = packAtlas(s, o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->entries.size(), 1u);
  EXPECT_LE(r->entries[0].width, 512);
  EXPECT_LT(r->entries[0].texelsPerMeter, o.texelsPerMeter);
  EXPECT_EQ(r->entryOfInstance[1], -1);
  EXPECT_EQ(r->warnings.size(), 2u);
}

TEST(Atlas, AbsurdOptionsAreRefused) {
  Scene s;
  addQuad(s, 1, 1, 0);
  AtlasOptions o;
  o.texelsPerMeter = -1;
  EXPECT_FALSE(packAtlas(s, o).ok());
  o.texelsPerMeter = NAN;
  EXPECT_FALSE(packAtlas(s, o).ok());
  o = {};
  o.maxPageSize = 1 << 20;
  auto r = packAtlas(s, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("maxPageSize"), std::string::npos);
}

}  // namespace
