// cook::Scene: what the importer makes of a glTF level, in world space and
// glim's units (metres, linear radiance). Plain data; every bake stage reads it.
// See docs/gltf-conventions.md for how glTF and extras.glim map onto it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;
  void extend(const glm::vec3& p) {
    if (empty) { min = max = p; empty = false; return; }
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

// One glTF primitive: indexed triangles with one material.
struct Primitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // empty when the file has none (importer computes flat ones? no: see docs)
  std::vector<glm::vec4> tangents;  // xyz + handedness w; may be empty
  std::vector<glm::vec2> uv0;       // TEXCOORD_0, may be empty
  std::vector<glm::vec2> uv1;       // TEXCOORD_1 = lightmap UV set, may be empty
  std::vector<uint32_t> indices;    // triangle list, 3 per triangle, degenerate ones dropped
  int material = -1;                // index into Scene::materials, -1 = default material
  bool draco = false;               // decoded from KHR_draco_mesh_compression
  Bounds bounds;                    // object space

  bool hasLightmapUV() const { return !uv1.empty(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

// The texel layout of generated lightmap UVs (cooker/unwrap): uv1 = layout texel /
// (width, height). At texelsPerUnit (texels per object-space unit) an instance's atlas
// rectangle is exactly width × height, so chart texels and padding stay whole texels.
// group >= 0: the layout is shared by every mesh of that group (each with one lightmapped
// instance), whose charts were packed together; the atlas gives them one rectangle.
struct LightmapGrid {
  int width = 0, height = 0;
  float texelsPerUnit = 0.0f;
  int group = -1;
};

// One glTF mesh, stored once however many nodes use it.
struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::optional<bool> unwrap;    // extras.glim.unwrap: generate lightmap UVs (true) or never (false)
  std::optional<bool> lightmap;  // extras.glim.lightmap: lightmapped (true) or probe-lit (false)
  std::optional<LightmapGrid> lightmapGrid;  // set when the uv1 were generated
  bool hasLightmapUV() const {
    for (const auto& p : primitives) if (!p.hasLightmapUV()) return false;
    return !primitives.empty();
  }
};

struct TextureTransform {
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;
  int texCoord = -1;  // overrides TextureRef::texCoord when >= 0
};

struct TextureRef {
  int image = -1;     // index into Scene::images, -1 = none
  int texCoord = 0;   // which UV set
  float scale = 1.0f; // normalTexture.scale / occlusionTexture.strength
  std::optional<TextureTransform> transform;  // KHR_texture_transform
  bool valid() const { return image >= 0; }
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct SkinParams {
  float curvatureScale = 1.0f;  // extras.glim.skin.curvatureScale
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  glm::vec3 emissive{0.0f};  // linear radiance: emissiveFactor x KHR_materials_emissive_strength
  TextureRef baseColorTexture;
  TextureRef metallicRoughnessTexture;
  TextureRef normalTexture;
  TextureRef occlusionTexture;
  TextureRef emissiveTexture;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  std::optional<SkinParams> skin;
};

// Decoded image, always RGBA8 (sRGB or linear as the material slot implies).
struct Image {
  std::string name;
  std::string uri;            // as written in the file ("" for embedded)
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width*height*4; empty if it could not be decoded
  bool loaded() const { return !rgba.empty(); }
};

// A mesh placed in the world.
struct Instance {
  std::string name;      // node name
  int node = -1;         // glTF node index
  int mesh = -1;         // index into Scene::meshes
  glm::mat4 transform{1.0f};  // object -> world
  bool dynamic = false;  // extras.glim.dynamic
  std::optional<bool> lightmap;  // extras.glim.lightmap on the node (wins over the mesh's)
  // extras.glim.texelsPerMeter on the node or its nearest ancestor that has one: this
  // instance's lightmap density, whatever density the bake chooses for the rest.
  std::optional<float> texelsPerMeter;
  // Static and every primitive has TEXCOORD_1: baked into the lightmap.
  // Static without it: lit like a dynamic object, by the probes.
  // prepareLightmaps (cooker/plan/lightmap_policy.h) re-decides it by the lightmap
  // policy, generating UVs where asked, and says why in lightmapReason.
  bool lightmapped = false;
  std::string lightmapReason;  // "" until prepareLightmaps has run
};

// KHR_lights_punctual. Directional = the runtime sun; point/spot = static lights.
enum class PunctualType : uint8_t { Directional, Point, Spot };
struct PunctualLight {
  std::string name;
  PunctualType type = PunctualType::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;       // directional: irradiance (W/m^2-ish units of radiance*sr); point/spot: candela-like
  float range = 0.0f;           // 0 = infinite
  float innerConeAngle = 0.0f;  // spot only, radians
  float outerConeAngle = 0.785398f;
  glm::vec3 position{0.0f};     // world
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world, the direction light travels
  int node = -1;
};

// extras.glim.light: static emissive shapes, rendered into the captures.
enum class ShapeType : uint8_t { Sphere, Box };
struct ShapeLight {
  std::string name;
  ShapeType type = ShapeType::Sphere;
  glm::vec3 radiance{0.0f};
  float radius = 0.0f;               // sphere
  glm::vec3 size{0.0f};              // box, full extents in node space
  glm::mat4 transform{1.0f};         // node -> world (centre at the node origin)
  int node = -1;
};

enum class SkyType : uint8_t { None, Constant, Gradient, Image };
struct Sky {
  SkyType type = SkyType::None;
  glm::vec3 radiance{0.0f};   // Constant
  glm::vec3 zenith{0.0f};     // Gradient
  glm::vec3 horizon{0.0f};
  glm::vec3 ground{0.0f};
  std::string image;          // Image: path as resolved against the glTF's folder
  std::string source;         // "" = the file's extras.glim.sky; else where it came from ("--sky ...")
  float scale = 1.0f;
  // Equirectangular image decoded to linear float RGB, when type == Image.
  int imageWidth = 0;
  int imageHeight = 0;
  std::vector<float> imageRgb;
};

struct ProbeVolume {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  float spacing = 2.0f;
};

struct Camera {
  std::string name;
  glm::mat4 transform{1.0f};  // camera -> world; looks down -Z, +Y up
  bool perspective = true;
  float yfov = 0.8f;          // radians
  float aspect = 0.0f;        // 0 = from the viewport
  float znear = 0.1f;
  float zfar = 0.0f;          // 0 = infinite
  float xmag = 1.0f, ymag = 1.0f;  // orthographic
};

struct ImportStats {
  size_t degenerateTrianglesDropped = 0;
  size_t dracoPrimitives = 0;
};

// The lightmap density prepareLightmaps (cooker/plan/lightmap_policy.h) decided, where it
// came from, and what the atlas makes of it (docs/bake.md "Density and probes").
struct LightmapDensity {
  float texelsPerMeter = 0.0f;
  std::string source;         // "--texels-per-meter", "extras.glim.texelsPerMeter", "--lightmap-budget", ...
  double budget = 0.0;        // the valid texels aimed for; 0 when a density was given
  size_t texels = 0;          // valid texels of the atlas (before the back-face test)
  int pages = 0, pageSize = 0;
  double occupancy = 0.0;     // texels / page texels
  int steps = 0;              // densities tried by the search
};

struct Scene {
  std::string sourcePath;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<Instance> instances;
  std::vector<PunctualLight> lights;     // all KHR_lights_punctual instances
  std::vector<ShapeLight> shapeLights;
  Sky sky;
  std::optional<float> texelsPerMeter;   // extras.glim.texelsPerMeter
  std::optional<LightmapDensity> lightmapDensity;  // set by prepareLightmaps
  std::vector<ProbeVolume> probeVolumes; // extras.glim.probes (object or array)
  std::vector<Camera> cameras;           // named cameras only
  std::vector<std::string> warnings;
  ImportStats stats;

  // The directional light used as the sun (first directional), or nullptr.
  const PunctualLight* sun() const {
    for (const auto& l : lights) if (l.type == PunctualType::Directional) return &l;
    return nullptr;
  }
};

}  // namespace glim::cook
