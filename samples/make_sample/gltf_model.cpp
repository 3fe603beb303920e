#include "samples/make_sample/gltf_model.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "samples/make_sample/draco_primitive.h"

namespace glim::sample {
namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
constexpr int kNoTarget = 0;  // a Draco payload is no vertex buffer

// The shortest decimal that reads back as the same float, so the JSON says
// 0.18 rather than 0.18000000715255737 (and stays the same on every run).
double tidy(float f) {
  if (f == 0.0f) return 0.0;  // no "-0.0" in the file
  char text[32];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, double(f));
    if (std::strtof(text, nullptr) == f) break;
  }
  return std::strtod(text, nullptr);
}

tinygltf::Value number(float f) { return tinygltf::Value(tidy(f)); }

tinygltf::Value vec3Value(const glm::vec3& v) {
  return tinygltf::Value(tinygltf::Value::Array{number(v.x), number(v.y), number(v.z)});
}

std::vector<double> tidyVector(std::initializer_list<float> values) {
  std::vector<double> out;
  for (float f : values) out.push_back(tidy(f));
  return out;
}

tinygltf::Value glimExtras(tinygltf::Value::Object glim) {
  return tinygltf::Value(tinygltf::Value::Object{{"glim", tinygltf::Value(std::move(glim))}});
}

class ModelBuilder {
 public:
  ModelBuilder(tinygltf::Model& model, const std::string& binUri) : model_(model) {
    model_.buffers.emplace_back();
    model_.buffers[0].uri = binUri;
  }

  int bufferView(const void* bytes, size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) & ~size_t(3), 0);  // 4-byte alignment for every view
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // bufferView -1: the data lives in a Draco payload.
  int accessor(int view, int componentType, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  template <class Vec>
  int floatAttribute(const std::vector<Vec>& values, int type) {
    const int view = bufferView(values.data(), values.size() * sizeof(Vec), kArrayBuffer);
    return accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, values.size());
  }

  void setBounds(int accessorIndex, const glm::vec3& lo, const glm::vec3& hi) {
    tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(accessorIndex)];
    a.minValues = {lo.x, lo.y, lo.z};
    a.maxValues = {hi.x, hi.y, hi.z};
  }

  static int indexComponentType(size_t vertexCount) {
    return vertexCount <= 0xffff ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }

  tinygltf::Primitive plainPrimitive(const MeshData& mesh) {
    tinygltf::Primitive p;
    const int position = floatAttribute(mesh.positions, TINYGLTF_TYPE_VEC3);
    glm::vec3 lo = mesh.positions.front(), hi = lo;
    for (const glm::vec3& v : mesh.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    setBounds(position, lo, hi);  // POSITION min/max are required by glTF
    p.attributes["POSITION"] = position;
    p.attributes["NORMAL"] = floatAttribute(mesh.normals, TINYGLTF_TYPE_VEC3);
    p.attributes["TEXCOORD_0"] = floatAttribute(mesh.uv0, TINYGLTF_TYPE_VEC2);
    if (mesh.hasLightmapUV()) p.attributes["TEXCOORD_1"] = floatAttribute(mesh.uv1, TINYGLTF_TYPE_VEC2);

    const int componentType = indexComponentType(mesh.vertexCount());
    int view;
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      const std::vector<uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
      view = bufferView(narrow.data(), narrow.size() * sizeof(uint16_t), kElementArrayBuffer);
    } else {
      view = bufferView(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), kElementArrayBuffer);
    }
    p.indices = accessor(view, componentType, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
    p.mode = TINYGLTF_MODE_TRIANGLES;
    return p;
  }

  Result<tinygltf::Primitive> dracoPrimitive(const MeshData& mesh, const std::string& label) {
    auto encoded = encodeDracoPrimitive(mesh, label);
    if (!encoded) return encoded.error();
    const DracoPrimitive& d = *encoded;
    tinygltf::Primitive p;
    tinygltf::Value::Object ids;
    auto attribute = [&](const char* name, int dracoId, int type) {
      if (dracoId < 0) return;
      p.attributes[name] = accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, type, d.pointCount);
      ids[name] = tinygltf::Value(dracoId);
    };
    attribute("POSITION", d.positionId, TINYGLTF_TYPE_VEC3);
    setBounds(p.attributes["POSITION"], d.positionMin, d.positionMax);
    attribute("NORMAL", d.normalId, TINYGLTF_TYPE_VEC3);
    attribute("TEXCOORD_0", d.uv0Id, TINYGLTF_TYPE_VEC2);
    attribute("TEXCOORD_1", d.uv1Id, TINYGLTF_TYPE_VEC2);
    p.indices = accessor(-1, indexComponentType(d.pointCount), TINYGLTF_TYPE_SCALAR, 3 * d.triangleCount);
    p.mode = TINYGLTF_MODE_TRIANGLES;

    const int view = bufferView(d.bytes.data(), d.bytes.size(), kNoTarget);
    p.extensions[kDracoExtension] = tinygltf::Value(tinygltf::Value::Object{
        {"bufferView", tinygltf::Value(view)}, {"attributes", tinygltf::Value(std::move(ids))}});
    return p;
  }

 private:
  tinygltf::Model& model_;
};

tinygltf::Material material(const SampleMaterial& m) {
  tinygltf::Material out;
  out.name = m.name;
  out.pbrMetallicRoughness.baseColorFactor = tidyVector({m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a});
  out.pbrMetallicRoughness.metallicFactor = tidy(m.metallic);
  out.pbrMetallicRoughness.roughnessFactor = tidy(m.roughness);
  if (m.skinCurvatureScale) {
    out.extras = glimExtras({{"skin", tinygltf::Value(tinygltf::Value::Object{
                                          {"curvatureScale", number(*m.skinCurvatureScale)}})}});
  }
  return out;
}

tinygltf::Node node(const SampleNode& n) {
  tinygltf::Node out;
  out.name = n.name;
  out.mesh = n.mesh;
  out.camera = n.camera;
  out.children = n.children;
  if (n.translation != glm::vec3(0.0f)) out.translation = tidyVector({n.translation.x, n.translation.y, n.translation.z});
  if (n.rotation != glm::quat(1, 0, 0, 0)) out.rotation = tidyVector({n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w});
  if (n.sun) {
    out.extensions["KHR_lights_punctual"] =
        tinygltf::Value(tinygltf::Value::Object{{"light", tinygltf::Value(0)}});
  }
  tinygltf::Value::Object glim;
  if (n.dynamic) glim["dynamic"] = tinygltf::Value(true);
  if (n.shapeLight) {
    const ShapeLightDesc& l = *n.shapeLight;
    tinygltf::Value::Object light{{"radiance", vec3Value(l.radiance)}};
    if (l.type == ShapeLightDesc::Type::Sphere) {
      light["type"] = tinygltf::Value(std::string("sphere"));
      light["radius"] = number(l.radius);
    } else {
      light["type"] = tinygltf::Value(std::string("box"));
      light["size"] = vec3Value(l.size);
    }
    glim["light"] = tinygltf::Value(std::move(light));
  }
  if (!glim.empty()) out.extras = glimExtras(std::move(glim));
  return out;
}

tinygltf::Camera camera(const SampleCamera& c) {
  tinygltf::Camera out;
  out.name = c.name;
  out.type = "perspective";
  out.perspective.yfov = tidy(c.yfov);
  out.perspective.aspectRatio = tidy(c.aspect);
  out.perspective.znear = tidy(c.znear);
  out.perspective.zfar = tidy(c.zfar);
  return out;
}

tinygltf::Value sceneExtras(const SampleScene& s) {
  return glimExtras({
      {"sky", tinygltf::Value(tinygltf::Value::Object{{"zenith", vec3Value(s.sky.zenith)},
                                                      {"horizon", vec3Value(s.sky.horizon)},
                                                      {"ground", vec3Value(s.sky.ground)}})},
      {"texelsPerMeter", number(s.texelsPerMeter)},
      {"probes", tinygltf::Value(tinygltf::Value::Object{{"min", vec3Value(s.probes.min)},
                                                         {"max", vec3Value(s.probes.max)},
                                                         {"spacing", number(s.probes.spacing)}})},
  });
}

}  // namespace

Result<tinygltf::Model> buildGltfModel(const SampleScene& scene, GeometryEncoding encoding,
                                       const std::string& binUri) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "glim-make-sample";
  ModelBuilder builder(model, binUri);

  for (const SampleMesh& m : scene.meshes) {
    tinygltf::Mesh mesh;
    mesh.name = m.name;
    if (encoding == GeometryEncoding::Draco) {
      auto primitive = builder.dracoPrimitive(m.data, m.name);
      if (!primitive) return primitive.error();
      mesh.primitives.push_back(std::move(*primitive));
    } else {
      mesh.primitives.push_back(builder.plainPrimitive(m.data));
    }
    mesh.primitives.back().material = m.material;
    model.meshes.push_back(std::move(mesh));
  }
  for (const SampleMaterial& m : scene.materials) model.materials.push_back(material(m));
  for (const SampleNode& n : scene.nodes) model.nodes.push_back(node(n));
  for (const SampleCamera& c : scene.cameras) model.cameras.push_back(camera(c));

  tinygltf::Light sun;
  sun.name = scene.sun.name;
  sun.type = "directional";
  sun.color = tidyVector({scene.sun.color.r, scene.sun.color.g, scene.sun.color.b});
  sun.intensity = tidy(scene.sun.intensity);
  model.lights.push_back(sun);  // serialised as KHR_lights_punctual (and listed in extensionsUsed)

  tinygltf::Scene s;
  s.name = scene.name;
  s.nodes = scene.roots;
  s.extras = sceneExtras(scene);
  model.scenes.push_back(std::move(s));
  model.defaultScene = 0;

  if (encoding == GeometryEncoding::Draco) {
    model.extensionsUsed.push_back(kDracoExtension);
    model.extensionsRequired.push_back(kDracoExtension);
  }
  return model;
}

}  // namespace glim::sample
