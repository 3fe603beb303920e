#include "samples/make_sample/box_mesh.h"

#include <array>

#include "samples/make_sample/chart_layout.h"

namespace glim::sample {
namespace {

// A face spans s (right) and t (up) with s x t = normal, so the quad
// (-,-) (+,-) (+,+) (-,+) is counter-clockwise seen from outside.
struct FaceFrame {
  BoxFace bit;
  glm::vec3 normal;
  glm::vec3 s;
  glm::vec3 t;
};

constexpr std::array<FaceFrame, 6> kFaces = {{
    {kFacePosX, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
    {kFaceNegX, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {kFacePosY, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {kFaceNegY, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {kFacePosZ, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
    {kFaceNegZ, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
}};

float extentAlong(const glm::vec3& size, const glm::vec3& axis) {
  return glm::dot(size, glm::abs(axis));
}

}  // namespace

MeshData buildBoxMesh(const glm::vec3& size, BoxFaces faces, const LightmapUV& lightmap) {
  std::vector<const FaceFrame*> emitted;
  std::vector<ChartSize> charts;
  for (const FaceFrame& face : kFaces) {
    const float w = extentAlong(size, face.s);
    const float h = extentAlong(size, face.t);
    if (!(faces & face.bit) || w <= 0.0f || h <= 0.0f) continue;
    emitted.push_back(&face);
    charts.push_back({w, h});
  }

  ChartLayout layout;
  if (lightmap.enabled) layout = layoutCharts(charts, lightmapGutterMetres(lightmap.texelsPerMeter));

  MeshData mesh;
  const glm::vec3 half = 0.5f * size;
  constexpr std::array<glm::vec2, 4> kCorners = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  for (size_t f = 0; f < emitted.size(); ++f) {
    const FaceFrame& face = *emitted[f];
    const float w = static_cast<float>(charts[f].width);
    const float h = static_cast<float>(charts[f].height);
    const glm::vec3 centre = face.normal * extentAlong(half, face.normal);
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (const glm::vec2& c : kCorners) {
      const float s = c.x * w, t = c.y * h;  // metres from the face's (-,-) corner
      mesh.positions.push_back(centre + face.s * (s - 0.5f * w) + face.t * (t - 0.5f * h));
      mesh.normals.push_back(face.normal);
      mesh.uv0.push_back({s, h - t});  // glTF's V runs down the image
      if (lightmap.enabled) mesh.uv1.push_back(chartPointToUV(layout.charts[f], s, t));
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  }
  return mesh;
}

}  // namespace glim::sample
