// Every plain/Draco pair in the shared Khronos assets decodes to the same
// geometry within Draco's quantisation. Draco reorders (and may merge or split)
// vertices, so each Draco vertex is matched to the nearest plain vertex by all of
// its attributes, and the triangles are compared as sets of matched corners.
#include <algorithm>
#include <array>
#include <set>

#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

// The Khronos Draco samples were written with glTF-Pipeline's default
// quantisation: 11 bits position, 10 bits texture coordinates, 8 bits normals.
// A decoded value is within half a step of the original; allow one step. Normals
// are octahedral-encoded: one step on the octahedron moves a unit-vector component
// by up to about two steps of 2/(2^8-1), so they get two.
struct Tolerance {
  float position, normal, uv;
};

Tolerance toleranceFor(const cook::Primitive& plain) {
  const glm::vec3 extent = plain.bounds.max - plain.bounds.min;
  const float range = std::max({extent.x, extent.y, extent.z});
  float uvRange = 0.0f;
  for (const auto& uv : plain.uv0) uvRange = std::max({uvRange, std::abs(uv.x), std::abs(uv.y)});
  return {range / float((1 << 11) - 1), 2.0f * 2.0f / float((1 << 8) - 1), std::max(uvRange, 1.0f) / float((1 << 10) - 1)};
}

struct Errors {
  float position = 0, normal = 0, uv = 0;
};

// Index of the plain vertex matching draco vertex d within tolerance, or -1; records the errors.
int match(const cook::Primitive& plain, const cook::Primitive& draco, size_t d, const Tolerance& tol, Errors& worst) {
  int best = -1;
  float bestScore = 1e30f;
  Errors bestErr;
  for (size_t p = 0; p < plain.positions.size(); ++p) {
    Errors e;
    const glm::vec3 dp = glm::abs(plain.positions[p] - draco.positions[d]);
    e.position = std::max({dp.x, dp.y, dp.z});
    if (e.position > tol.position) continue;
    if (!plain.normals.empty()) {
      const glm::vec3 dn = glm::abs(plain.normals[p] - draco.normals[d]);
      e.normal = std::max({dn.x, dn.y, dn.z});
      if (e.normal > tol.normal) continue;
    }
    if (!plain.uv0.empty()) {
      const glm::vec2 du = glm::abs(plain.uv0[p] - draco.uv0[d]);
      e.uv = std::max(du.x, du.y);
      if (e.uv > tol.uv) continue;
    }
    const float score = e.position / tol.position + e.normal / tol.normal + e.uv / tol.uv;
    if (score < bestScore) { bestScore = score; best = int(p); bestErr = e; }
  }
  if (best >= 0) {
    worst.position = std::max(worst.position, bestErr.position);
    worst.normal = std::max(worst.normal, bestErr.normal);
    worst.uv = std::max(worst.uv, bestErr.uv);
  }
  return best;
}

// Plain vertices with identical attributes are one vertex for the comparison.
std::vector<uint32_t> canonicalVertices(const cook::Primitive& p) {
  std::vector<uint32_t> canon(p.positions.size());
  for (size_t i = 0; i < canon.size(); ++i) {
    canon[i] = uint32_t(i);
    for (size_t j = 0; j < i; ++j)
      if (p.positions[j] == p.positions[i] && (p.normals.empty() || p.normals[j] == p.normals[i]) &&
          (p.uv0.empty() || p.uv0[j] == p.uv0[i])) { canon[i] = canon[j]; break; }
  }
  return canon;
}

using Triangle = std::array<uint32_t, 3>;
Triangle rotated(uint32_t a, uint32_t b, uint32_t c) {  // same winding, smallest first
  if (a <= b && a <= c) return {a, b, c};
  if (b <= a && b <= c) return {b, c, a};
  return {c, a, b};
}

void expectSameGeometry(const std::string& plainPath, const std::string& dracoPath) {
  auto plain = cook::importScene(plainPath);
  auto draco = cook::importScene(dracoPath);
  ASSERT_TRUE(plain.ok()) << plain.message();
  ASSERT_TRUE(draco.ok()) << draco.message();
  ASSERT_EQ(plain->meshes.size(), draco->meshes.size());
  for (size_t m = 0; m < plain->meshes.size(); ++m) {
    ASSERT_EQ(plain->meshes[m].primitives.size(), draco->meshes[m].primitives.size());
    for (size_t pi = 0; pi < plain->meshes[m].primitives.size(); ++pi) {
      const auto& p = plain->meshes[m].primitives[pi];
      const auto& d = draco->meshes[m].primitives[pi];
      EXPECT_TRUE(d.draco);
      ASSERT_EQ(p.triangleCount(), d.triangleCount());
      ASSERT_EQ(p.normals.empty(), d.normals.empty());
      ASSERT_EQ(p.uv0.empty(), d.uv0.empty());
      const Tolerance tol = toleranceFor(p);
      const auto canon = canonicalVertices(p);
      Errors worst;
      std::vector<uint32_t> toPlain(d.positions.size());
      for (size_t v = 0; v < d.positions.size(); ++v) {
        const int k = match(p, d, v, tol, worst);
        if (k < 0) {
          size_t nearest = 0;
          for (size_t q = 1; q < p.positions.size(); ++q)
            if (glm::distance(p.positions[q], d.positions[v]) < glm::distance(p.positions[nearest], d.positions[v])) nearest = q;
          FAIL() << dracoPath << ": Draco vertex " << v << " matches no plain vertex within tolerance; nearest by position "
                 << nearest << " is " << glm::distance(p.positions[nearest], d.positions[v]) << " away, normal error "
                 << (p.normals.empty() ? 0.0f : glm::distance(p.normals[nearest], d.normals[v])) << ", uv error "
                 << (p.uv0.empty() ? 0.0f : glm::distance(p.uv0[nearest], d.uv0[v]));
        }
        toPlain[v] = canon[size_t(k)];
      }
      std::multiset<Triangle> plainTris, dracoTris;
      for (size_t t = 0; t < p.indices.size(); t += 3)
        plainTris.insert(rotated(canon[p.indices[t]], canon[p.indices[t + 1]], canon[p.indices[t + 2]]));
      for (size_t t = 0; t < d.indices.size(); t += 3)
        dracoTris.insert(rotated(toPlain[d.indices[t]], toPlain[d.indices[t + 1]], toPlain[d.indices[t + 2]]));
      EXPECT_TRUE(plainTris == dracoTris) << dracoPath << ": triangles differ after matching vertices";
      std::printf("%s: max error position %.3g (tol %.3g), normal %.3g (tol %.3g), uv %.3g (tol %.3g)\n",
                  dracoPath.c_str(), double(worst.position), double(tol.position), double(worst.normal),
                  double(tol.normal), double(worst.uv), double(tol.uv));
    }
  }
}

TEST(DracoPairs, BoxMatchesPlain) {
  const std::string plain = sharedAsset("khronos/Box/glTF/Box.gltf");
  GLIM_REQUIRE_ASSET(plain);
  expectSameGeometry(plain, sharedAsset("khronos/Box/glTF-Draco/Box.gltf"));
}

TEST(DracoPairs, DuckMatchesPlain) {
  const std::string plain = sharedAsset("khronos/Duck/glTF/Duck.gltf");
  GLIM_REQUIRE_ASSET(plain);
  expectSameGeometry(plain, sharedAsset("khronos/Duck/glTF-Draco/Duck.gltf"));
}

// Any folder under khronos/ with both a glTF/ and a glTF-Draco/ variant is compared too.
TEST(DracoPairs, EveryPairInTheAssets) {
  const std::string root = sharedAsset("khronos");
  GLIM_REQUIRE_ASSET(root);
  int pairs = 0;
  for (const auto& e : std::filesystem::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    const auto plain = e.path() / "glTF" / (name + ".gltf");
    const auto draco = e.path() / "glTF-Draco" / (name + ".gltf");
    if (!std::filesystem::exists(plain) || !std::filesystem::exists(draco)) continue;
    SCOPED_TRACE(name);
    expectSameGeometry(plain.string(), draco.string());
    ++pairs;
  }
  EXPECT_GE(pairs, 2);  // Box and Duck at least
}

}  // namespace
}  // namespace glim::test
