#include "cooker/import/scene_graph.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cooker/import/glim_extras.h"
#include "cooker/import/json_value.h"

namespace glim::cook::detail {
namespace {

Result<glm::mat4> localTransform(const ImportContext& ctx, const tinygltf::Node& n, const std::string& el) {
  if (!n.matrix.empty()) {
    if (auto s = checkNumbers(n.matrix, 16, el + " matrix"); !s) return ctx.prefixed(s.error());
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = float(n.matrix[size_t(c * 4 + r)]);  // glTF is column-major
    return m;
  }
  glm::vec3 t(0.0f), s(1.0f);
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  if (!n.translation.empty()) {
    if (auto st = checkNumbers(n.translation, 3, el + " translation"); !st) return ctx.prefixed(st.error());
    t = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  }
  if (!n.rotation.empty()) {
    if (auto st = checkNumbers(n.rotation, 4, el + " rotation"); !st) return ctx.prefixed(st.error());
    q = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));  // glTF: x,y,z,w
    const float len = glm::length(q);
    if (!(len > 0.0f)) return ctx.error(el, "rotation is a zero quaternion");
    q /= len;
  }
  if (!n.scale.empty()) {
    if (auto st = checkNumbers(n.scale, 3, el + " scale"); !st) return ctx.prefixed(st.error());
    s = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  }
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), s);
}

Status addPunctualLight(const ImportContext& ctx, const tinygltf::Node& n, int nodeIndex, const glm::mat4& world) {
  auto ext = n.extensions.find("KHR_lights_punctual");
  if (ext == n.extensions.end()) return {};
  const std::string p = "/nodes/" + std::to_string(nodeIndex) + "/extensions/KHR_lights_punctual/light";
  const auto* li = member(ext->second, "light");
  if (!li || !li->IsInt()) return ctx.error(p, "missing or not an index");
  const int index = li->GetNumberAsInt();
  if (index < 0 || size_t(index) >= ctx.model->lights.size()) return ctx.error(p, "light " + std::to_string(index) + " does not exist");
  const auto& gl = ctx.model->lights[size_t(index)];
  const std::string el = "light " + std::to_string(index);
  PunctualLight l;
  l.name = gl.name.empty() ? n.name : gl.name;
  l.node = nodeIndex;
  if (gl.type == "directional") l.type = PunctualType::Directional;
  else if (gl.type == "point") l.type = PunctualType::Point;
  else if (gl.type == "spot") l.type = PunctualType::Spot;
  else return ctx.error(el, "type '" + gl.type + "' is not directional, point or spot");
  if (!gl.color.empty()) {
    if (auto s = checkNumbers(gl.color, 3, el + " color"); !s) return ctx.prefixed(s.error());
    l.color = glm::vec3(float(gl.color[0]), float(gl.color[1]), float(gl.color[2]));
  }
  if (!std::isfinite(gl.intensity) || gl.intensity < 0) return ctx.error(el, "intensity must be a non-negative number");
  if (!std::isfinite(gl.range) || gl.range < 0) return ctx.error(el, "range must be a non-negative number");
  l.intensity = float(gl.intensity);
  l.range = float(gl.range);
  if (l.type == PunctualType::Spot) {
    const double inner = gl.spot.innerConeAngle, outer = gl.spot.outerConeAngle;
    if (!(inner >= 0 && inner < outer && outer <= glm::half_pi<double>() + 1e-6))
      return ctx.error(el, "spot cone angles need 0 <= inner < outer <= pi/2");
    l.innerConeAngle = float(inner);
    l.outerConeAngle = float(outer);
  }
  l.position = glm::vec3(world[3]);
  const glm::vec3 dir = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);  // lights shine down their local -Z
  if (!(glm::length(dir) > 0.0f)) return ctx.error("node " + std::to_string(nodeIndex), "light node has a degenerate transform");
  l.direction = glm::normalize(dir);
  ctx.scene->lights.push_back(l);
  return {};
}

Status addCamera(const ImportContext& ctx, const tinygltf::Node& n, int nodeIndex, const glm::mat4& world) {
  if (n.camera < 0) return {};
  if (size_t(n.camera) >= ctx.model->cameras.size())
    return ctx.error("node " + std::to_string(nodeIndex), "camera " + std::to_string(n.camera) + " does not exist");
  const auto& gc = ctx.model->cameras[size_t(n.camera)];
  Camera c;
  c.name = gc.name.empty() ? n.name : gc.name;
  if (c.name.empty()) return {};  // only named cameras are views
  c.transform = world;
  if (gc.type == "orthographic") {
    c.perspective = false;
    c.xmag = float(gc.orthographic.xmag);
    c.ymag = float(gc.orthographic.ymag);
    c.znear = float(gc.orthographic.znear);
    c.zfar = float(gc.orthographic.zfar);
  } else {
    c.yfov = float(gc.perspective.yfov);
    c.aspect = float(gc.perspective.aspectRatio);
    c.znear = float(gc.perspective.znear);
    c.zfar = float(gc.perspective.zfar);
  }
  ctx.scene->cameras.push_back(c);
  return {};
}

struct Pending {
  int node;
  glm::mat4 parent;
  bool dynamic;  // a dynamic node moves its children with it
  std::optional<float> texelsPerMeter;  // the nearest ancestor's extras.glim.texelsPerMeter
};

}  // namespace

Status importSceneGraph(const ImportContext& ctx) {
  const auto& model = *ctx.model;
  std::vector<int> roots;
  int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (sceneIndex >= 0) {
    if (size_t(sceneIndex) >= model.scenes.size()) return ctx.error("/scene", "scene " + std::to_string(sceneIndex) + " does not exist");
    if (model.scenes.size() > 1) ctx.warn("/scenes", "only scene " + std::to_string(sceneIndex) + " is imported");
    const auto& sc = model.scenes[size_t(sceneIndex)];
    roots = sc.nodes;
    if (auto s = readSceneExtras(extrasFromJson(sc.extras_json_string), "/scenes/" + std::to_string(sceneIndex) + "/extras/glim", ctx); !s)
      return ctx.prefixed(s.error());
  } else {
    // No scenes: every node that is nobody's child is a root.
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(int(i));
  }

  std::vector<bool> visited(model.nodes.size(), false);
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f), false, std::nullopt});
  while (!stack.empty()) {
    const Pending cur = stack.back();
    stack.pop_back();
    const std::string el = "node " + std::to_string(cur.node);
    if (cur.node < 0 || size_t(cur.node) >= model.nodes.size()) return ctx.error(el, "does not exist");
    if (visited[size_t(cur.node)]) return ctx.error(el, "reached twice (a cycle, or more than one parent)");
    visited[size_t(cur.node)] = true;
    const auto& n = model.nodes[size_t(cur.node)];
    auto local = localTransform(ctx, n, el);
    if (!local) return local.error();
    const glm::mat4 world = cur.parent * local.value();
    auto extras = readNodeExtras(extrasFromJson(n.extras_json_string), "/nodes/" + std::to_string(cur.node) + "/extras/glim", ctx);
    if (!extras) return ctx.prefixed(extras.error());
    const bool dynamic = cur.dynamic || extras->dynamic;
    const std::optional<float> density = extras->texelsPerMeter ? extras->texelsPerMeter : cur.texelsPerMeter;

    if (n.mesh >= 0) {
      if (size_t(n.mesh) >= ctx.scene->meshes.size()) return ctx.error(el, "mesh " + std::to_string(n.mesh) + " does not exist");
      const Mesh& mesh = ctx.scene->meshes[size_t(n.mesh)];
      if (mesh.primitives.empty()) {
        ctx.warn(el, "mesh " + std::to_string(n.mesh) + " has no triangle primitives; no instance");
      } else {
        Instance inst;
        inst.name = n.name;
        inst.node = cur.node;
        inst.mesh = n.mesh;
        inst.transform = world;
        inst.dynamic = dynamic;
        inst.lightmap = extras->lightmap;
        inst.texelsPerMeter = density;
        inst.lightmapped = !dynamic && mesh.hasLightmapUV();
        ctx.scene->instances.push_back(inst);
      }
      if (n.skin >= 0) ctx.warn(el, "skinning is not imported; the mesh is placed in its bind pose");
    }
    if (extras->light) {
      ShapeLight light = *extras->light;
      light.name = n.name;
      light.node = cur.node;
      light.transform = world;
      ctx.scene->shapeLights.push_back(light);
    }
    if (auto s = addPunctualLight(ctx, n, cur.node, world); !s) return s;
    if (auto s = addCamera(ctx, n, cur.node, world); !s) return s;
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, world, dynamic, density});
  }
  return {};
}

}  // namespace glim::cook::detail
