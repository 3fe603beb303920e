#include "samples/make_sample/courtyard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include <glm/gtc/constants.hpp>
#include <glm/gtx/quaternion.hpp>

#include "samples/make_sample/box_mesh.h"
#include "samples/make_sample/sphere_mesh.h"

namespace glim::sample {
namespace {

constexpr float kHalfExtent = 20.0f;     // the courtyard is 40 m x 40 m
constexpr float kWallHeight = 4.0f;
constexpr float kWallThickness = 0.4f;
constexpr float kTexelsPerMeter = 6.0f;
constexpr float kArcadeDepth = 5.2f;     // from the north wall's inner face
constexpr float kArcadeCeiling = 3.5f;   // underside of the roof slab
constexpr float kRoofThickness = 0.3f;
constexpr float kBenchHeight = 0.8f;
// Long walls and the roof are split into pieces no longer than this: a
// mesh's lightmap is square, and a 40 m x 4 m wall would fill a fifth of it.
constexpr float kMaxPieceLength = 10.0f;

const glm::vec3 kUp{0.0f, 1.0f, 0.0f};

glm::quat yaw(float radians) { return glm::angleAxis(radians, kUp); }

// A gap in a wall: [from, to] along the wall, [bottom, top] in height.
struct Opening {
  float from, to, bottom, top;
};

// A straight wall whose local +X runs along `axis` from `start` (mid-thickness, ground level).
struct WallRun {
  const char* name;
  glm::vec3 start;
  bool alongZ;
  float length;
  std::vector<Opening> openings;  // sorted by `from`
};

class CourtyardBuilder {
 public:
  SampleScene scene;

  int material(const char* name, glm::vec3 albedo, float metallic, float roughness) {
    scene.materials.push_back({name, glm::vec4(albedo, 1.0f), metallic, roughness, std::nullopt});
    return static_cast<int>(scene.materials.size()) - 1;
  }

  // Boxes of the same size, faces and material share one mesh (one glTF mesh, many nodes).
  int boxMesh(const char* name, glm::vec3 size, BoxFaces faces, int mat, bool lightmapped) {
    size = glm::round(size * 1000.0f) / 1000.0f;  // millimetres: 16.4 - 14.8 and 26.4 - 24.8 are one size
    const auto key = std::make_tuple(size.x, size.y, size.z, faces, mat, lightmapped);
    if (auto it = boxes_.find(key); it != boxes_.end()) return it->second;
    char label[96];
    std::snprintf(label, sizeof label, "%s_%.2fx%.2fx%.2f", name, double(size.x), double(size.y), double(size.z));
    const int index = addMesh(label, buildBoxMesh(size, faces, lightmapUV(lightmapped)), mat);
    boxes_.emplace(key, index);
    return index;
  }

  int sphereMesh(const char* name, float radius, int subdivisions, int mat, bool lightmapped) {
    return addMesh(name, buildSphereMesh(radius, subdivisions, lightmapUV(lightmapped)), mat);
  }

  int node(int parent, const std::string& name, glm::vec3 translation, int mesh = -1) {
    SampleNode n;
    n.name = name;
    n.translation = translation;
    n.mesh = mesh;
    scene.nodes.push_back(std::move(n));
    const int index = static_cast<int>(scene.nodes.size()) - 1;
    if (parent < 0) scene.roots.push_back(index);
    else scene.nodes[static_cast<size_t>(parent)].children.push_back(index);
    return index;
  }

  SampleNode& at(int index) { return scene.nodes[static_cast<size_t>(index)]; }

  // A camera node at `eye` looking at `target` (glTF cameras look down their -Z).
  void camera(int parent, const char* name, glm::vec3 eye, glm::vec3 target, float yfov) {
    scene.cameras.push_back({name, yfov, 16.0f / 9.0f, 0.05f, 200.0f});
    const int n = node(parent, name, eye);
    at(n).rotation = glm::quatLookAtRH(glm::normalize(target - eye), kUp);
    at(n).camera = static_cast<int>(scene.cameras.size()) - 1;
  }

  // Full-height pieces between openings, and sill/lintel pieces below/above each.
  void wall(int parent, const WallRun& run, int mat) {
    const glm::vec3 along = run.alongZ ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::quat rotation = run.alongZ ? yaw(-glm::half_pi<float>()) : glm::quat(1, 0, 0, 0);
    int piece = 0;
    auto place = [&](float from, float to, float bottom, float top, BoxFaces faces) {
      const int pieces = std::max(1, static_cast<int>(std::ceil((to - from) / kMaxPieceLength - 1e-3f)));
      // Whole millimetres, the last piece taking the remainder, so pieces meet without a crack.
      const float length = std::round((to - from) / static_cast<float>(pieces) * 1000.0f) / 1000.0f;
      float pieceFrom = from;
      for (int k = 0; k < pieces; ++k) {
        const float pieceLength = k < pieces - 1 ? length : to - pieceFrom;
        BoxFaces f = faces;
        if (k > 0) f &= static_cast<BoxFaces>(~kFaceNegX);           // ends hidden against the next piece
        if (k < pieces - 1) f &= static_cast<BoxFaces>(~kFacePosX);
        const int mesh = boxMesh("wall", {pieceLength, top - bottom, kWallThickness}, f, mat, true);
        const float centreAlong = pieceFrom + 0.5f * pieceLength;
        pieceFrom += pieceLength;
        const glm::vec3 centre = run.start + along * centreAlong + kUp * (0.5f * (bottom + top));
        const int n = node(parent, std::string(run.name) + "_" + std::to_string(piece++), centre, mesh);
        at(n).rotation = rotation;
      }
    };
    float cursor = 0.0f;
    for (const Opening& o : run.openings) {
      if (o.from > cursor) place(cursor, o.from, 0.0f, kWallHeight, kNoBottom);
      if (o.bottom > 0.0f) place(o.from, o.to, 0.0f, o.bottom, kNoBottom);  // sill: top face seen
      if (o.top < kWallHeight) place(o.from, o.to, o.top, kWallHeight, kAllFaces);  // lintel: underside seen
      cursor = o.to;
    }
    if (cursor < run.length) place(cursor, run.length, 0.0f, kWallHeight, kNoBottom);
  }

 private:
  LightmapUV lightmapUV(bool lightmapped) const {
    return lightmapped ? LightmapUV::atDensity(kTexelsPerMeter) : LightmapUV::none();
  }

  // Names stay unique (pieces of one size can differ in which faces they keep).
  int addMesh(const std::string& name, MeshData data, int mat) {
    const int uses = ++meshNameUses_[name];
    scene.meshes.push_back({uses == 1 ? name : name + "_" + std::to_string(uses), std::move(data), mat});
    return static_cast<int>(scene.meshes.size()) - 1;
  }

  std::map<std::tuple<float, float, float, BoxFaces, int, bool>, int> boxes_;
  std::map<std::string, int> meshNameUses_;
};

// A standing figure of boxes and a sphere, 1.72 m tall, its feet at `feet`, facing
// its local +Z turned by `heading`; one arm hangs, the other is held out to the side
// (a thin shape whose shadow shows how sharp a tier draws it). Dynamic: the root
// carries the flag and the parts move with it.
int figure(CourtyardBuilder& b, int parent, const std::string& name, glm::vec3 feet, float heading, int cloth,
           int limbs) {
  const int root = b.node(parent, name, feet);
  b.at(root).rotation = yaw(heading);
  b.at(root).dynamic = true;
  const int leg = b.boxMesh("figure_leg", {0.16f, 0.84f, 0.2f}, kAllFaces, limbs, false);
  b.node(root, name + "_leg_left", {-0.1f, 0.42f, 0.0f}, leg);
  b.node(root, name + "_leg_right", {0.1f, 0.42f, 0.0f}, leg);
  b.node(root, name + "_torso", {0.0f, 1.14f, 0.0f},
         b.boxMesh("figure_torso", {0.44f, 0.6f, 0.24f}, kAllFaces, cloth, false));
  b.node(root, name + "_arm_down", {-0.285f, 1.13f, 0.0f},
         b.boxMesh("figure_arm", {0.11f, 0.62f, 0.13f}, kAllFaces, limbs, false));
  b.node(root, name + "_arm_out", {0.53f, 1.38f, 0.0f},
         b.boxMesh("figure_arm_out", {0.62f, 0.11f, 0.13f}, kAllFaces, limbs, false));
  b.node(root, name + "_head", {0.0f, 1.59f, 0.0f}, b.sphereMesh("figure_head", 0.13f, 8, limbs, false));
  return root;
}

}  // namespace

float skinSphereRadiusMetres(float curvature) {
  const float inverseRadiusUnits = curvature * (1.0f / kSkinRadiusMinUnits - 1.0f / kSkinRadiusMaxUnits) +
                                   1.0f / kSkinRadiusMaxUnits;
  return kSkinCurvatureScale / (1000.0f * inverseRadiusUnits);  // inverts 1/r = |H| * k / 1000
}

SampleScene buildCourtyard() {
  CourtyardBuilder b;
  SampleScene& s = b.scene;
  s.name = "courtyard";
  s.texelsPerMeter = kTexelsPerMeter;
  s.probes = {{-19.5f, 0.5f, -19.5f}, {19.5f, 6.5f, 19.5f}, 2.0f};
  // Linear radiance. Sky irradiance on open ground is about pi * 0.5; the sun gives ~8x that.
  s.sky = {{0.18f, 0.35f, 0.85f}, {0.65f, 0.75f, 0.90f}, {0.20f, 0.18f, 0.15f}};
  s.sun = {"sun", {1.0f, 0.93f, 0.82f}, 12.0f};

  // Albedos stay below 0.8: no real building material is white.
  const int ground = b.material("courtyard_paving", {0.42f, 0.40f, 0.36f}, 0.0f, 0.9f);
  const int plaster = b.material("wall_plaster", {0.70f, 0.66f, 0.58f}, 0.0f, 0.85f);
  const int stone = b.material("column_stone", {0.60f, 0.58f, 0.54f}, 0.0f, 0.7f);
  const int roof = b.material("roof_terracotta", {0.55f, 0.30f, 0.20f}, 0.0f, 0.8f);
  const int wood = b.material("bench_wood", {0.45f, 0.30f, 0.18f}, 0.0f, 0.75f);
  const int gold = b.material("panel_yellow_metal", {1.00f, 0.78f, 0.20f}, 1.0f, 0.3f);
  const int red = b.material("paint_red", {0.60f, 0.12f, 0.10f}, 0.0f, 0.6f);
  const int blue = b.material("paint_blue", {0.10f, 0.22f, 0.60f}, 0.0f, 0.4f);
  const int green = b.material("paint_green", {0.15f, 0.40f, 0.12f}, 0.0f, 0.6f);
  const int orange = b.material("paint_orange", {0.70f, 0.35f, 0.08f}, 0.0f, 0.4f);
  const int skin = b.material("skin", {0.80f, 0.56f, 0.46f}, 0.0f, 0.5f);
  const int cloth = b.material("figure_cloth", {0.20f, 0.32f, 0.55f}, 0.0f, 0.8f);
  const int limbs = b.material("figure_wood", {0.62f, 0.45f, 0.30f}, 0.0f, 0.6f);
  s.materials[static_cast<size_t>(skin)].skinCurvatureScale = kSkinCurvatureScale;

  // Ground: the top face of a zero-height box, one lightmap chart.
  b.node(-1, "ground", {0, 0, 0},
         b.boxMesh("ground", {2 * kHalfExtent, 0, 2 * kHalfExtent}, kFacePosY, ground, true));

  // Perimeter walls: north solid (behind the arcade), doorways south and west, windows east.
  const float inner = kHalfExtent - kWallThickness;
  const float mid = kHalfExtent - 0.5f * kWallThickness;
  const int walls = b.node(-1, "walls", {0, 0, 0});
  b.wall(walls, {"wall_north", {-kHalfExtent, 0, -mid}, false, 2 * kHalfExtent, {}}, plaster);
  b.wall(walls, {"wall_south", {-kHalfExtent, 0, mid}, false, 2 * kHalfExtent, {{19.0f, 21.0f, 0.0f, 3.0f}}}, plaster);
  b.wall(walls, {"wall_west", {-mid, 0, -inner}, true, 2 * inner, {{23.6f, 25.6f, 0.0f, 3.0f}}}, plaster);
  b.wall(walls, {"wall_east", {mid, 0, -inner}, true, 2 * inner,
                 {{14.8f, 16.4f, 1.2f, 2.6f}, {24.8f, 26.4f, 1.2f, 2.6f}}}, plaster);

  // Arcade: a roof slab on a colonnade; the sun comes from behind it, so the
  // walk underneath sees only sky through the colonnade and bounced light.
  const int arcade = b.node(-1, "colonnade", {0, 0, 0});  // not "arcade": that is the camera
  const float roofFront = -inner + kArcadeDepth;
  const int roofPiece = b.boxMesh("roof", {2 * inner / 4, kRoofThickness, kArcadeDepth},
                                  kFacePosY | kFaceNegY | kFacePosZ, roof, true);
  for (int i = 0; i < 4; ++i) {
    b.node(arcade, "arcade_roof_" + std::to_string(i),
           {-inner + (static_cast<float>(i) + 0.5f) * (2 * inner / 4), kArcadeCeiling + 0.5f * kRoofThickness,
            -inner + 0.5f * kArcadeDepth},
           roofPiece);
  }
  const int column = b.boxMesh("column", {0.4f, kArcadeCeiling, 0.4f}, kNoBottom & ~kFacePosY, stone, true);
  for (int i = 0; i < 10; ++i) {
    b.node(arcade, "arcade_column_" + std::to_string(i),
           {-18.0f + 4.0f * static_cast<float>(i), 0.5f * kArcadeCeiling, roofFront - 0.4f}, column);
  }
  const float lampZ = -inner + 0.5f * kArcadeDepth;
  for (const auto& [name, x] : {std::pair{"lamp_west", -10.0f}, std::pair{"lamp_east", 10.0f}}) {
    const int lamp = b.node(arcade, name, {x, 2.8f, lampZ});
    b.at(lamp).shapeLight = ShapeLightDesc{ShapeLightDesc::Type::Sphere, 0.15f, {}, {30.0f, 22.0f, 12.0f}};
  }
  const int panelLight = b.node(arcade, "arcade_box_light", {0, kArcadeCeiling - 0.05f, lampZ});
  b.at(panelLight).shapeLight = ShapeLightDesc{ShapeLightDesc::Type::Box, 0, {1.2f, 0.08f, 0.5f}, {10.0f, 10.0f, 9.5f}};

  // Free-standing pieces in the open courtyard.
  const int props = b.node(-1, "props", {0, 0, 0});
  const int obelisk = b.boxMesh("obelisk", {0.5f, 5.0f, 0.5f}, kNoBottom, stone, true);
  b.node(props, "obelisk_west", {-8.0f, 2.5f, 6.0f}, obelisk);
  b.node(props, "obelisk_east", {8.0f, 2.5f, 6.0f}, obelisk);
  b.node(props, "plinth", {0, 0.25f, 2.0f}, b.boxMesh("plinth", {3.0f, 0.5f, 3.0f}, kNoBottom, stone, true));
  b.node(props, "stone_ball", {0, 0.5f + 0.6f, 2.0f}, b.sphereMesh("stone_ball", 0.6f, 8, stone, true));
  // The yellow metallic panel hangs on the south wall's sunlit inner face.
  b.node(props, "metal_panel", {8.0f, 1.8f, inner - 0.03f},
         b.boxMesh("panel", {2.4f, 1.6f, 0.06f}, kAllFaces & ~kFacePosZ, gold, true));
  const glm::vec3 bench{4.0f, 0.5f * kBenchHeight, 11.0f};
  b.node(props, "skin_bench", bench, b.boxMesh("bench", {1.6f, kBenchHeight, 0.5f}, kNoBottom, wood, true));

  // Dynamic objects, probe-lit (no lightmap UVs): two in sun, two under the arcade.
  const int dynamic = b.node(-1, "dynamic", {0, 0, 0});
  const int crate = b.boxMesh("crate_red", {0.8f, 0.8f, 0.8f}, kAllFaces, red, false);
  const int crateGreen = b.boxMesh("crate_green", {0.8f, 0.8f, 0.8f}, kAllFaces, green, false);
  const int crateSun = b.node(dynamic, "crate_sun", {-4.0f, 0.4f, 8.0f}, crate);
  b.at(crateSun).rotation = yaw(glm::radians(25.0f));
  b.node(dynamic, "ball_sun", {6.0f, 0.35f, 2.0f}, b.sphereMesh("ball_blue", 0.35f, 10, blue, false));
  b.node(dynamic, "crate_shade", {-8.0f, 0.4f, -17.5f}, crateGreen);
  b.node(dynamic, "ball_shade", {10.0f, 0.35f, -16.5f}, b.sphereMesh("ball_orange", 0.35f, 10, orange, false));
  for (int n : b.at(dynamic).children) b.at(n).dynamic = true;

  // The tiers' stage: west of the obelisks, in full sun and in front of the "plaza"
  // camera (the overview's dynamic objects are at the edge of the dynamic shadow
  // distance), a figure, a stack of crates, a signpost and a table, all dynamic. Only
  // the dynamic-shadow tiers draw their shadows (soft with ESM, a hard edge with the
  // hard tier); the static tier draws none, while the obelisk's static shadow beside
  // them is in every tier.
  const int stage = b.node(-1, "tiers_stage", {0, 0, 0});
  figure(b, stage, "figure", {-9.97f, 0.0f, -0.8f}, glm::radians(-100.0f), cloth, limbs);
  const int stack = b.node(stage, "crate_stack", {-12.25f, 0.0f, -2.23f});
  b.at(stack).dynamic = true;
  b.node(stack, "crate_stack_low", {0.0f, 0.4f, 0.0f}, crate);
  const int top = b.node(stack, "crate_stack_top", {0.05f, 1.2f, -0.05f}, crateGreen);
  b.at(top).rotation = yaw(glm::radians(30.0f));
  const int post = b.node(stage, "signpost", {-7.21f, 0.0f, -2.51f});
  b.at(post).dynamic = true;
  b.node(post, "signpost_pole", {0.0f, 1.2f, 0.0f},
         b.boxMesh("signpost_pole", {0.1f, 2.4f, 0.1f}, kAllFaces, wood, false));
  b.node(post, "signpost_board", {0.0f, 2.05f, 0.08f},
         b.boxMesh("signpost_board", {1.0f, 0.5f, 0.05f}, kAllFaces, wood, false));
  const int table = b.node(stage, "table", {-12.0f, 0.0f, 2.0f});
  b.at(table).dynamic = true;
  b.at(table).rotation = yaw(glm::radians(20.0f));
  b.node(table, "table_top", {0.0f, 0.72f, 0.0f},
         b.boxMesh("table_top", {1.6f, 0.06f, 0.9f}, kAllFaces, wood, false));
  const int tableLeg = b.boxMesh("table_leg", {0.06f, 0.69f, 0.06f}, kAllFaces, wood, false);
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 corner{(i & 1) ? 0.7f : -0.7f, 0.345f, (i & 2) ? 0.37f : -0.37f};
    b.node(table, "table_leg_" + std::to_string(i), corner, tableLeg);
  }

  // Skin spheres in a row on the bench, smallest (highest curvature) first.
  // They are dynamic: skin belongs to characters, and a 2 cm sphere is far
  // below the lightmap's 1/6 m texels anyway.
  const int skinRow = b.node(-1, "skin_row", bench + kUp * (0.5f * kBenchHeight));
  constexpr float kGap = 0.06f;
  float rowLength = kGap * (kSkinCurvatures.size() - 1);
  for (float c : kSkinCurvatures) rowLength += 2.0f * skinSphereRadiusMetres(c);
  float x = -0.5f * rowLength;
  for (float c : kSkinCurvatures) {
    const float r = skinSphereRadiusMetres(c);
    char name[48];
    std::snprintf(name, sizeof name, "skin_sphere_%.1fcm", double(r * 100.0f));
    const int n = b.node(skinRow, name, {x + r, r, 0}, b.sphereMesh(name, r, 8, skin, false));
    b.at(n).dynamic = true;
    x += 2.0f * r + kGap;
  }

  // Sun: 25 degrees above the horizon from the north-north-west, so walls
  // cast shadows over twice their height and the arcade stays in shade.
  const float elevation = glm::radians(25.0f), azimuth = glm::radians(30.0f);
  const glm::vec3 travel(std::cos(elevation) * std::sin(azimuth), -std::sin(elevation),
                         std::cos(elevation) * std::cos(azimuth));
  const int sun = b.node(-1, "sun", {0, 30.0f, 0});
  b.at(sun).rotation = glm::quatLookAtRH(travel, kUp);
  b.at(sun).sun = true;

  const int cameras = b.node(-1, "cameras", {0, 0, 0});
  b.camera(cameras, "overview", {0, 28.0f, 34.0f}, {0, 0, -2.0f}, 0.9f);
  b.camera(cameras, "arcade", {-17.0f, 1.7f, lampZ + 1.2f}, {6.0f, 1.2f, lampZ - 0.2f}, 1.0f);
  b.camera(cameras, "skin", bench + glm::vec3(0, 0.65f, 0.9f), bench + glm::vec3(0, 0.48f, 0), 0.6f);
  b.camera(cameras, "plaza", {-16.4f, 3.6f, 0.13f}, {-9.19f, 0.3f, 0.68f}, 0.9f);
  return s;
}

}  // namespace glim::sample
