// SampleScene: a generated level as plain data (meshes, materials, a node
// tree, cameras, sun, sky, extras.glim settings), independent of how it is
// written. gltf_model.cpp turns it into glTF, plain or Draco-compressed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "samples/make_sample/mesh_data.h"

namespace glim::sample {

struct SampleMaterial {
  std::string name;
  glm::vec4 baseColor{0.5f, 0.5f, 0.5f, 1.0f};  // linear
  float metallic = 0.0f;
  float roughness = 0.8f;
  std::optional<float> skinCurvatureScale;  // extras.glim.skin.curvatureScale
};

struct SampleMesh {
  std::string name;
  MeshData data;
  int material = -1;
};

// extras.glim.light: a static emissive shape centred on its node.
struct ShapeLightDesc {
  enum class Type { Sphere, Box };
  Type type = Type::Sphere;
  float radius = 0.0f;        // sphere
  glm::vec3 size{0.0f};       // box, full extents
  glm::vec3 radiance{0.0f};   // linear radiance
};

struct SampleNode {
  std::string name;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  int mesh = -1;
  int camera = -1;
  bool sun = false;       // carries the scene's directional light
  bool dynamic = false;   // extras.glim.dynamic
  std::optional<ShapeLightDesc> shapeLight;
  std::vector<int> children;
};

struct SampleCamera {
  std::string name;
  float yfov = 0.8f;  // radians
  float aspect = 16.0f / 9.0f;
  float znear = 0.05f;
  float zfar = 200.0f;
};

// KHR_lights_punctual directional light; it shines along its node's -Z.
struct SampleSun {
  std::string name = "sun";
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // irradiance on a surface facing the sun
};

struct GradientSky {
  glm::vec3 zenith{0.0f};
  glm::vec3 horizon{0.0f};
  glm::vec3 ground{0.0f};  // radiance of directions below the horizon
};

struct ProbeGrid {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  float spacing = 2.0f;
};

struct SampleScene {
  std::string name;
  std::vector<SampleMaterial> materials;
  std::vector<SampleMesh> meshes;
  std::vector<SampleNode> nodes;
  std::vector<int> roots;  // top-level nodes of the one glTF scene
  std::vector<SampleCamera> cameras;
  SampleSun sun;
  GradientSky sky;
  float texelsPerMeter = 6.0f;
  ProbeGrid probes;
};

}  // namespace glim::sample
