// Lightmap or probes per instance (cooker/plan/lightmap_policy.h): size and width
// against the texel, extras.glim.lightmap, --unwrap and extras.glim.unwrap; the checks
// of authored TEXCOORD_1 (overlap, outside [0, 1]); the plan's per-instance reasons; the
// atlas giving a generated layout whole texels.
#include <gtest/gtest.h>

#include <filesystem>

#include "cooker/atlas/atlas.h"
#include "cooker/import/import.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/unwrap/validate_uv1.h"
#include "unwrap_test_meshes.h"

namespace {

using namespace glim::cook;
using namespace glim::cook::test;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::string all(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

// A box of the given size, as a static instance; returns its instance index.
size_t addBox(Scene& s, glm::vec3 size, const std::string& name, glm::vec3 at = glm::vec3(0.0f)) {
  Mesh m = cubeMesh(true);
  m.name = name;
  for (glm::vec3& p : m.primitives[0].positions) p = p * size;
  s.meshes.push_back(m);
  Instance inst;
  inst.name = name;
  inst.mesh = int(s.meshes.size() - 1);
  inst.transform[3] = glm::vec4(at, 1.0f);
  s.instances.push_back(inst);
  return s.instances.size() - 1;
}

// Two unit quads side by side; uv1 of the second = the first's (tiled), mirrored, or beside it.
enum class Uv1 { Tiled, Mirrored, Beside, Outside };
size_t addQuads(Scene& s, Uv1 kind, float size = 4.0f) {
  Mesh m;
  m.name = "quads";
  Primitive p;
  p.positions = {{0, 0, 0}, {size, 0, 0}, {size, 0, size}, {0, 0, size},
                 {2 * size, 0, 0}, {3 * size, 0, 0}, {3 * size, 0, size}, {2 * size, 0, size}};
  p.indices = {0, 2, 1, 0, 3, 2, 4, 6, 5, 4, 7, 6};
  const std::vector<glm::vec2> a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.uv1 = a;
  for (const glm::vec2& u : a) {
    switch (kind) {
      case Uv1::Tiled: p.uv1.push_back(u); break;
      case Uv1::Mirrored: p.uv1.push_back({1.0f - u.x, u.y}); break;
      case Uv1::Beside: p.uv1.push_back({u.x * 0.45f + 0.55f, u.y}); break;
      case Uv1::Outside: p.uv1.push_back({u.x + 1.5f, u.y}); break;
    }
  }
  if (kind == Uv1::Beside)
    for (size_t i = 0; i < 4; ++i) p.uv1[i].x *= 0.45f;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.name = "quads";
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = true;
  s.instances.push_back(inst);
  return s.instances.size() - 1;
}

TEST(LightmapPolicy, LargeSurfacesWithoutUvsGetGeneratedOnesAndWholeTexels) {
  Scene s;
  s.sourcePath = "room.gltf";
  const size_t big = addBox(s, glm::vec3(6.0f, 3.0f, 5.0f), "room");
  s.instances[big].transform = glm::mat4(2.0f);  // twice the size in the world
  s.instances[big].transform[3][3] = 1.0f;
  BakeOptions o;
  o.texelsPerMeter = 4;
  auto r = prepareLightmaps(s, o);
  ASSERT_TRUE(r.ok()) << r.message();
  const Instance& inst = s.instances[big];
  EXPECT_TRUE(inst.lightmapped) << inst.lightmapReason;
  EXPECT_TRUE(has(inst.lightmapReason, "generated lightmap UVs (no TEXCOORD_1; 6 charts")) << inst.lightmapReason;
  ASSERT_EQ(r->unwrapped.size(), 1u);
  const Mesh& mesh = s.meshes[0];
  ASSERT_TRUE(mesh.lightmapGrid.has_value());
  EXPECT_NEAR(mesh.lightmapGrid->texelsPerUnit, 8.0f, 1e-4f) << "the instance's scale times the density";
  auto plan = planBake(s, o);
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_TRUE(plan->instances[big].lightmapped);
  EXPECT_EQ(plan->instances[big].reason, inst.lightmapReason);
  AtlasOptions ao;
  ao.texelsPerMeter = 4;
  auto atlas = packAtlas(s, ao);
  ASSERT_TRUE(atlas.ok()) << atlas.message();
  ASSERT_EQ(atlas->entries.size(), 1u);
  EXPECT_EQ(atlas->entries[0].width, mesh.lightmapGrid->width) << "one layout texel per atlas texel";
  EXPECT_EQ(atlas->entries[0].height, mesh.lightmapGrid->height);
}

TEST(LightmapPolicy, SmallAndThinInstancesAreProbeLitUnlessForced) {
  Scene s;
  const size_t cup = addBox(s, glm::vec3(0.2f), "cup");
  const size_t pole = addBox(s, glm::vec3(0.03f, 4.0f, 0.03f), "pole", glm::vec3(3, 0, 0));
  const size_t wall = addBox(s, glm::vec3(4.0f, 3.0f, 0.2f), "wall", glm::vec3(6, 0, 0));
  const size_t forced = addBox(s, glm::vec3(0.2f), "vase", glm::vec3(12, 0, 0));
  s.instances[forced].lightmap = true;
  BakeOptions o;
  o.texelsPerMeter = 16;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  // 0.24 m² at 16 texels/m is 61 texels: above the default 16; at 4 texels/m it is small.
  EXPECT_TRUE(s.instances[cup].lightmapped) << s.instances[cup].lightmapReason;
  EXPECT_FALSE(s.instances[pole].lightmapped);
  EXPECT_TRUE(has(s.instances[pole].lightmapReason, "thin: ")) << s.instances[pole].lightmapReason;
  EXPECT_TRUE(has(s.instances[pole].lightmapReason, "under --lightmap-min-width 1")) << s.instances[pole].lightmapReason;
  EXPECT_TRUE(s.instances[wall].lightmapped) << s.instances[wall].lightmapReason;
  o.texelsPerMeter = 4;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  EXPECT_FALSE(s.instances[cup].lightmapped);
  EXPECT_TRUE(has(s.instances[cup].lightmapReason, "small: 0.24 m² (3.84 texels at 4 texels/m)")) << s.instances[cup].lightmapReason;
  EXPECT_TRUE(s.instances[forced].lightmapped) << s.instances[forced].lightmapReason;
  EXPECT_TRUE(has(s.instances[forced].lightmapReason, "the node's extras.glim.lightmap is true"));
  o.lightmapMinTexels = 0;
  o.lightmapMinWidth = 0;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  EXPECT_TRUE(s.instances[cup].lightmapped) << "no limits: every static instance with UVs";
  EXPECT_TRUE(s.instances[pole].lightmapped);
  auto plan = planBake(s, o);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->lightmappedInstances, 4u);
}

TEST(LightmapPolicy, OverridesAndUnwrapModes) {
  Scene s;
  const size_t a = addBox(s, glm::vec3(4.0f), "a");
  const size_t b = addBox(s, glm::vec3(4.0f), "b", glm::vec3(10, 0, 0));
  const size_t d = addBox(s, glm::vec3(4.0f), "d", glm::vec3(20, 0, 0));
  s.meshes[size_t(s.instances[b].mesh)].lightmap = false;
  s.meshes[size_t(s.instances[d].mesh)].unwrap = false;
  s.instances[d].dynamic = true;
  BakeOptions o;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  EXPECT_TRUE(s.instances[a].lightmapped);
  EXPECT_FALSE(s.instances[b].lightmapped);
  EXPECT_TRUE(has(s.instances[b].lightmapReason, "the mesh's extras.glim.lightmap is false"));
  EXPECT_FALSE(s.instances[d].lightmapped);
  EXPECT_TRUE(has(s.instances[d].lightmapReason, "dynamic"));
  s.instances[d].dynamic = false;
  ASSERT_TRUE(prepareLightmaps(s, o).ok());
  EXPECT_FALSE(s.instances[d].lightmapped);
  EXPECT_TRUE(has(s.instances[d].lightmapReason, "no lightmap UVs (TEXCOORD_1) and extras.glim.unwrap is false"))
      << s.instances[d].lightmapReason;

  Scene never;
  addBox(never, glm::vec3(4.0f), "a");
  o.unwrap = UnwrapMode::Never;
  ASSERT_TRUE(prepareLightmaps(never, o).ok());
  EXPECT_FALSE(never.instances[0].lightmapped);
  EXPECT_TRUE(has(never.instances[0].lightmapReason, "--unwrap never")) << never.instances[0].lightmapReason;
  EXPECT_FALSE(never.meshes[0].hasLightmapUV());

  Scene always;
  addQuads(always, Uv1::Beside);
  o.unwrap = UnwrapMode::Always;
  auto r = prepareLightmaps(always, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(always.meshes[0].lightmapGrid.has_value()) << "--unwrap always replaces good authored UVs too";
  EXPECT_TRUE(has(always.instances[0].lightmapReason, "--unwrap always"));
  BakeOptions bad;
  bad.lightmapMinTexels = 2e6;
  EXPECT_FALSE(prepareLightmaps(always, bad).ok());
}

TEST(AuthoredUv1, OverlapIsDetected) {
  for (Uv1 kind : {Uv1::Tiled, Uv1::Mirrored, Uv1::Beside}) {
    Scene s;
    addQuads(s, kind);
    const Uv1Check c = checkUv1(s.meshes[0]);
    EXPECT_EQ(c.overlapping(), kind != Uv1::Beside) << int(kind) << ": share " << c.overlapShare();
    if (kind != Uv1::Beside) {
      EXPECT_GT(c.overlapShare(), 0.9);
    } else {
      EXPECT_EQ(c.overlappingPixels, 0u) << "triangles sharing an edge never count twice";
    }
  }
  // A fan of triangles around a vertex, each sharing edges with two others: no overlap.
  Mesh sphere = sphereMesh(2);
  for (Primitive& p : sphere.primitives)
    for (const glm::vec3& v : p.positions) p.uv1.push_back(glm::vec2(v.x, v.z) * 0.5f + 0.5f);  // folds: the two hemispheres
  EXPECT_TRUE(checkUv1(sphere).overlapping());
}

TEST(AuthoredUv1, OverlappingIsReplacedAndOutsideIsWarned) {
  Scene s;
  s.sourcePath = "level.gltf";
  addQuads(s, Uv1::Tiled);
  BakeOptions o;
  auto r = prepareLightmaps(s, o);
  ASSERT_TRUE(r.ok());
  const std::string w = all(r->warnings);
  EXPECT_TRUE(has(w, "level.gltf: mesh 0 'quads': TEXCOORD_1 overlaps itself")) << w;
  EXPECT_TRUE(has(w, "replaced by generated lightmap UVs")) << w;
  EXPECT_TRUE(s.meshes[0].lightmapGrid.has_value());
  EXPECT_FALSE(checkUv1(s.meshes[0]).overlapping());
  EXPECT_TRUE(s.instances[0].lightmapped);
  EXPECT_TRUE(has(s.instances[0].lightmapReason, "authored TEXCOORD_1 overlaps itself")) << s.instances[0].lightmapReason;

  Scene kept;
  kept.sourcePath = "level.gltf";
  addQuads(kept, Uv1::Mirrored);
  kept.meshes[0].unwrap = false;
  r = prepareLightmaps(kept, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(has(all(r->warnings), "kept (extras.glim.unwrap is false)")) << all(r->warnings);
  EXPECT_FALSE(kept.meshes[0].lightmapGrid.has_value());
  EXPECT_TRUE(kept.instances[0].lightmapped) << "the authored UVs are baked as they are";

  Scene outside;
  outside.sourcePath = "level.gltf";
  addQuads(outside, Uv1::Outside);
  r = prepareLightmaps(outside, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(has(all(r->warnings), "level.gltf: mesh 0 'quads': TEXCOORD_1 has 4 vertices outside [0, 1]")) << all(r->warnings);
  EXPECT_FALSE(outside.meshes[0].lightmapGrid.has_value()) << "outside but not overlapping: kept";

  Scene good;
  addQuads(good, Uv1::Beside);
  r = prepareLightmaps(good, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->warnings.empty()) << all(r->warnings);
  EXPECT_FALSE(good.meshes[0].lightmapGrid.has_value());
}

TEST(AuthoredUv1, SheenChairIsNotFlagged) {
  const std::string path = std::string(GLIM_SHARED_DIR) + "/assets/khronos/SheenChair/glTF/SheenChair.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  ImportOptions io;
  io.loadImages = false;
  auto s = importScene(path, io);
  ASSERT_TRUE(s.ok()) << s.message();
  size_t authored = 0;
  for (const Mesh& m : s->meshes) {
    if (!m.hasLightmapUV()) continue;
    ++authored;
    const Uv1Check c = checkUv1(m);
    EXPECT_FALSE(c.overlapping()) << m.name << ": " << c.overlapShare();
  }
  EXPECT_GT(authored, 0u);
}

}  // namespace
