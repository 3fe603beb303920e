// courtyard-draco.gltf is the same scene with every primitive in a
// KHR_draco_mesh_compression payload: the extension is declared and required,
// the accessors have no bufferView but keep count/type/componentType (and
// POSITION min/max), and what Draco decodes equals the plain file within the
// quantisation step, triangle by triangle (edgebreaker reorders them).
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "samples/make_sample/draco_primitive.h"
#include "tests/samples/generated_sample.h"

namespace glim::sample::test {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

TEST(DracoVariant, DeclaresAndRequiresTheExtension) {
  const GeneratedCourtyard& s = generatedCourtyard();
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_TRUE(contains(s.draco.extensionsUsed, kDraco));
  EXPECT_TRUE(contains(s.draco.extensionsRequired, kDraco));
  EXPECT_FALSE(contains(s.plain.extensionsUsed, kDraco));
  EXPECT_EQ(s.draco.meshes.size(), s.plain.meshes.size());
  EXPECT_EQ(s.draco.nodes.size(), s.plain.nodes.size());
}

TEST(DracoVariant, AccessorsPointIntoThePayloadOnly) {
  const GeneratedCourtyard& s = generatedCourtyard();
  ASSERT_TRUE(s.error.empty()) << s.error;
  const nlohmann::json gltf = readJson(s.dir / "courtyard-draco.gltf");
  const auto& accessors = gltf.at("accessors");
  for (const auto& mesh : gltf.at("meshes")) {
    for (const auto& primitive : mesh.at("primitives")) {
      const std::string name = mesh.at("name");
      ASSERT_TRUE(primitive.contains("extensions") && primitive["extensions"].contains(kDraco)) << name;
      const auto& ext = primitive["extensions"][kDraco];
      const int view = ext.at("bufferView");
      EXPECT_GT(gltf.at("bufferViews").at(static_cast<size_t>(view)).at("byteLength").get<int>(), 0) << name;
      const auto& ids = ext.at("attributes");
      for (const auto& [semantic, accessorIndex] : primitive.at("attributes").items()) {
        EXPECT_TRUE(ids.contains(semantic)) << name << ": " << semantic << " not in the Draco payload";
        const auto& a = accessors.at(accessorIndex.get<size_t>());
        EXPECT_FALSE(a.contains("bufferView")) << name << ": " << semantic;
        EXPECT_TRUE(a.contains("count") && a.contains("type") && a.contains("componentType")) << name;
        if (semantic == "POSITION") {
          EXPECT_TRUE(a.contains("min") && a.contains("max")) << name;
        }
      }
      const auto& indices = accessors.at(primitive.at("indices").get<size_t>());
      EXPECT_FALSE(indices.contains("bufferView")) << name;
    }
  }
}

TEST(DracoVariant, IsSmallerThanThePlainBuffer) {
  const GeneratedCourtyard& s = generatedCourtyard();
  ASSERT_TRUE(s.error.empty()) << s.error;
  const auto plain = std::filesystem::file_size(s.dir / "courtyard.bin");
  const auto draco = std::filesystem::file_size(s.dir / "courtyard-draco.bin");
  EXPECT_LT(draco * 2, plain) << "plain " << plain << " bytes, Draco " << draco << " bytes";
}

struct Corner {
  glm::vec3 position, normal;
  glm::vec2 uv0, uv1;
};

std::vector<std::array<Corner, 3>> triangles(const tinygltf::Model& model, const tinygltf::Primitive& p) {
  const auto positions = readVec3(model, p.attributes.at("POSITION"));
  const auto normals = readVec3(model, p.attributes.at("NORMAL"));
  const auto uv0 = readVec2(model, p.attributes.at("TEXCOORD_0"));
  std::vector<glm::vec2> uv1;
  if (p.attributes.count("TEXCOORD_1")) uv1 = readVec2(model, p.attributes.at("TEXCOORD_1"));
  const auto indices = readIndices(model, p.indices);
  std::vector<std::array<Corner, 3>> out(indices.size() / 3);
  for (size_t i = 0; i < indices.size(); ++i) {
    const uint32_t v = indices[i];
    out[i / 3][i % 3] = {positions.at(v), normals.at(v), uv0.at(v), uv1.empty() ? glm::vec2(0.0f) : uv1.at(v)};
  }
  return out;
}

float extent(const std::vector<std::array<Corner, 3>>& tris, glm::vec3 Corner::*member) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& t : tris) for (const Corner& c : t) lo = glm::min(lo, c.*member), hi = glm::max(hi, c.*member);
  const glm::vec3 d = hi - lo;
  return std::max({d.x, d.y, d.z});
}
float extent(const std::vector<std::array<Corner, 3>>& tris, glm::vec2 Corner::*member) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const auto& t : tris) for (const Corner& c : t) lo = glm::min(lo, c.*member), hi = glm::max(hi, c.*member);
  return std::max(hi.x - lo.x, hi.y - lo.y);
}

float maxAbs(glm::vec3 d) { return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}); }
float maxAbs(glm::vec2 d) { return std::max(std::abs(d.x), std::abs(d.y)); }

TEST(DracoVariant, DecodesToThePlainGeometryWithinQuantisation) {
  const GeneratedCourtyard& s = generatedCourtyard();
  ASSERT_TRUE(s.error.empty()) << s.error;
  float worstPosition = 0, worstNormal = 0, worstUv0 = 0, worstUv1 = 0;  // in quantisation steps
  float worstNormalAngle = 0;  // radians
  for (size_t m = 0; m < s.plain.meshes.size(); ++m) {
    const std::string& name = s.plain.meshes[m].name;
    const auto plain = triangles(s.plain, s.plain.meshes[m].primitives.at(0));
    auto draco = triangles(s.draco, s.draco.meshes.at(m).primitives.at(0));
    ASSERT_EQ(plain.size(), draco.size()) << name;
    EXPECT_EQ(s.plain.meshes[m].primitives[0].attributes.count("TEXCOORD_1"),
              s.draco.meshes[m].primitives[0].attributes.count("TEXCOORD_1")) << name;

    const float positionStep = extent(plain, &Corner::position) / float((1 << kDracoPositionBits) - 1);
    const float normalStep = 2.0f / float((1 << kDracoNormalBits) - 1);
    const float uv0Step = std::max(extent(plain, &Corner::uv0), 1e-6f) / float((1 << kDracoTexCoordBits) - 1);
    const float uv1Step = std::max(extent(plain, &Corner::uv1), 1e-6f) / float((1 << kDracoTexCoordBits) - 1);

    // Match each plain triangle to an unused decoded one with the same corner
    // positions, under a cyclic rotation (winding must survive).
    auto centroidX = [](const std::array<Corner, 3>& t) { return (t[0].position.x + t[1].position.x + t[2].position.x) / 3; };
    std::sort(draco.begin(), draco.end(), [&](const auto& a, const auto& b) { return centroidX(a) < centroidX(b); });
    std::vector<bool> used(draco.size(), false);
    size_t unmatched = 0;
    for (const auto& t : plain) {
      const float cx = centroidX(t);
      auto it = std::lower_bound(draco.begin(), draco.end(), cx - 2 * positionStep,
                                 [&](const auto& d, float x) { return centroidX(d) < x; });
      bool matched = false;
      for (; it != draco.end() && centroidX(*it) <= cx + 2 * positionStep && !matched; ++it) {
        const size_t k = static_cast<size_t>(it - draco.begin());
        if (used[k]) continue;
        for (int r = 0; r < 3 && !matched; ++r) {
          bool same = true;
          for (int c = 0; c < 3 && same; ++c) {
            same = maxAbs((*it)[static_cast<size_t>((c + r) % 3)].position - t[static_cast<size_t>(c)].position) <= positionStep;
          }
          if (!same) continue;
          matched = used[k] = true;
          for (int c = 0; c < 3; ++c) {
            const Corner& d = (*it)[static_cast<size_t>((c + r) % 3)];
            const Corner& p = t[static_cast<size_t>(c)];
            worstPosition = std::max(worstPosition, maxAbs(d.position - p.position) / positionStep);
            worstNormal = std::max(worstNormal, maxAbs(d.normal - p.normal) / normalStep);
            worstNormalAngle = std::max(worstNormalAngle, std::acos(std::min(1.0f, glm::dot(d.normal, p.normal))));
            worstUv0 = std::max(worstUv0, maxAbs(d.uv0 - p.uv0) / uv0Step);
            worstUv1 = std::max(worstUv1, maxAbs(d.uv1 - p.uv1) / uv1Step);
          }
        }
      }
      if (!matched) ++unmatched;
    }
    EXPECT_EQ(unmatched, 0u) << name << ": decoded triangles with no plain counterpart";
  }
  // Draco rounds to the nearest step: half a step, plus float noise. Normals
  // are quantised in octahedral coordinates, whose unfolding onto the sphere
  // stretches a step up to ~2x in places: allow two steps, and bound the angle.
  EXPECT_LE(worstPosition, 0.51f);
  EXPECT_LE(worstNormal, 2.0f);
  EXPECT_LE(worstNormalAngle, glm::radians(0.5f));
  EXPECT_LE(worstUv0, 0.51f);
  EXPECT_LE(worstUv1, 0.51f);
  std::printf("worst Draco error in quantisation steps: position %.3f normal %.3f (%.3f deg) uv0 %.3f uv1 %.3f\n",
              double(worstPosition), double(worstNormal), double(glm::degrees(worstNormalAngle)), double(worstUv0),
              double(worstUv1));
}

}  // namespace
}  // namespace glim::sample::test
