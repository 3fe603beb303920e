#include "cooker/import/geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cooker/import/accessor_reader.h"
#include "cooker/import/draco_primitive.h"
#include "cooker/import/glim_extras.h"
#include "cooker/import/json_value.h"

namespace glim::cook::detail {
namespace {

// A triangle whose area is below this fraction of its longest edge squared
// is a sliver no lightmap texel can land on: dropped like a collapsed one.
constexpr double kDegenerateRatio = 1e-7;

Result<VertexStreams> readAccessorStreams(const ImportContext& ctx, const tinygltf::Primitive& prim,
                                          const std::string& element) {
  VertexStreams s;
  struct Stream { const char* semantic; int components; ComponentRule rule; std::vector<float>* out; };
  const Stream streams[] = {
      {"POSITION", 3, ComponentRule::FloatOnly, &s.positions},
      {"NORMAL", 3, ComponentRule::FloatOnly, &s.normals},
      {"TANGENT", 4, ComponentRule::FloatOnly, &s.tangents},
      {"TEXCOORD_0", 2, ComponentRule::FloatOrNormalized, &s.uv0},
      {"TEXCOORD_1", 2, ComponentRule::FloatOrNormalized, &s.uv1},
  };
  if (!prim.attributes.count("POSITION")) return ctx.error(element, "no POSITION attribute");
  for (const auto& st : streams) {
    auto it = prim.attributes.find(st.semantic);
    if (it == prim.attributes.end()) continue;
    auto values = readFloatAccessor(ctx, it->second, st.components, st.rule, st.semantic);
    if (!values) return values.error();
    *st.out = std::move(values.value());
  }
  if (prim.indices >= 0) {
    auto idx = readIndexAccessor(ctx, prim.indices);
    if (!idx) return idx.error();
    s.indices = std::move(idx.value());
    s.indexed = true;
  }
  return s;
}

std::string accessorOrDraco(const tinygltf::Primitive& prim, const char* semantic, bool draco,
                            const std::string& element) {
  if (draco) return element + " (Draco)";
  auto it = prim.attributes.find(semantic);
  return it == prim.attributes.end() ? element : "accessor " + std::to_string(it->second);
}

bool allFinite(const std::vector<float>& v) {
  for (float f : v)
    if (!std::isfinite(f)) return false;
  return true;
}

bool isDegenerate(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 e0 = glm::dvec3(b) - glm::dvec3(a), e1 = glm::dvec3(c) - glm::dvec3(a), e2 = glm::dvec3(c) - glm::dvec3(b);
  const double longest = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
  return glm::length(glm::cross(e0, e1)) <= kDegenerateRatio * longest;
}

// Streams -> Primitive, with the checks that apply however the data was stored.
Result<Primitive> buildPrimitive(const ImportContext& ctx, const tinygltf::Primitive& prim, VertexStreams& s,
                                 bool draco, const std::string& element) {
  Primitive out;
  out.draco = draco;
  const size_t n = s.positions.size() / 3;
  const std::string posEl = accessorOrDraco(prim, "POSITION", draco, element);
  for (size_t i = 0; i < s.positions.size(); ++i)
    if (!std::isfinite(s.positions[i])) return ctx.error(posEl, "POSITION vertex " + std::to_string(i / 3) + " is not finite");
  struct Optional { const char* semantic; std::vector<float>* values; size_t components; };
  for (const Optional& o : {Optional{"NORMAL", &s.normals, 3}, Optional{"TANGENT", &s.tangents, 4},
                            Optional{"TEXCOORD_0", &s.uv0, 2}, Optional{"TEXCOORD_1", &s.uv1, 2}}) {
    if (o.values->empty()) continue;
    const std::string el = accessorOrDraco(prim, o.semantic, draco, element);
    if (o.values->size() != n * o.components)
      return ctx.error(el, std::string(o.semantic) + " has " + std::to_string(o.values->size() / o.components) +
                               " elements, POSITION has " + std::to_string(n));
    if (!allFinite(*o.values)) {
      ctx.warn(el, std::string(o.semantic) + " has non-finite values; attribute dropped");
      o.values->clear();
    }
  }
  for (size_t i = 0; i < n; ++i) {
    out.positions.emplace_back(s.positions[3 * i], s.positions[3 * i + 1], s.positions[3 * i + 2]);
    out.bounds.extend(out.positions.back());
    if (!s.normals.empty()) out.normals.emplace_back(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
    if (!s.tangents.empty())
      out.tangents.emplace_back(s.tangents[4 * i], s.tangents[4 * i + 1], s.tangents[4 * i + 2], s.tangents[4 * i + 3]);
    if (!s.uv0.empty()) out.uv0.emplace_back(s.uv0[2 * i], s.uv0[2 * i + 1]);
    if (!s.uv1.empty()) out.uv1.emplace_back(s.uv1[2 * i], s.uv1[2 * i + 1]);
  }

  std::vector<uint32_t> sequential;
  if (!s.indexed) {
    sequential.resize(n);
    for (size_t i = 0; i < n; ++i) sequential[i] = uint32_t(i);
  }
  const std::vector<uint32_t>& in = s.indexed ? s.indices : sequential;
  const std::string idxEl = draco ? element + " (Draco)" : s.indexed ? "accessor " + std::to_string(prim.indices) : element;
  for (size_t i = 0; i < in.size(); ++i)
    if (in[i] >= n)
      return ctx.error(idxEl, "index " + std::to_string(in[i]) + " at element " + std::to_string(i) +
                                  " is past the vertex count " + std::to_string(n));
  std::vector<uint32_t> tris;
  const int mode = draco ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  toTriangleList(mode, in, tris);
  if (mode == TINYGLTF_MODE_TRIANGLES && in.size() % 3)
    ctx.warn(idxEl, std::to_string(in.size() % 3) + " trailing indices do not make a triangle; ignored");
  size_t dropped = 0;
  out.indices.reserve(tris.size());
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    const uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
    if (a == b || b == c || a == c || isDegenerate(out.positions[a], out.positions[b], out.positions[c])) {
      ++dropped;
      continue;
    }
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  ctx.scene->stats.degenerateTrianglesDropped += dropped;
  if (prim.material >= 0 && size_t(prim.material) >= ctx.model->materials.size())
    return ctx.error(element, "material " + std::to_string(prim.material) + " does not exist");
  out.material = prim.material;
  return out;
}

}  // namespace

bool toTriangleList(int mode, const std::vector<uint32_t>& in, std::vector<uint32_t>& out) {
  out.clear();
  switch (mode) {
    case TINYGLTF_MODE_TRIANGLES:
      out.assign(in.begin(), in.begin() + std::ptrdiff_t(in.size() - in.size() % 3));
      return true;
    case TINYGLTF_MODE_TRIANGLE_STRIP:  // glTF: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
      for (size_t i = 0; i + 2 < in.size(); ++i)
        out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
      return true;
    case TINYGLTF_MODE_TRIANGLE_FAN:  // glTF: p_i = {v_{i+1}, v_{i+2}, v_0}
      for (size_t i = 0; i + 2 < in.size(); ++i) out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
      return true;
    default:
      return false;
  }
}

Status importMeshes(const ImportContext& ctx, const std::map<std::pair<int, int>, DracoExtension>& draco) {
  const auto& model = *ctx.model;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& gm = model.meshes[m];
    Mesh mesh;
    mesh.name = gm.name;
    if (auto st = readMeshExtras(extrasFromJson(gm.extras_json_string), "/meshes/" + std::to_string(m) + "/extras/glim", ctx, mesh);
        !st)
      return ctx.prefixed(st.error());
    for (size_t p = 0; p < gm.primitives.size(); ++p) {
      const auto& prim = gm.primitives[p];
      const std::string element = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      auto d = draco.find({int(m), int(p)});
      const bool isDraco = d != draco.end();
      if (prim.mode < TINYGLTF_MODE_POINTS || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
        return ctx.error(element, "mode " + std::to_string(prim.mode) + " is not a glTF primitive mode");
      if (!isDraco && prim.mode < TINYGLTF_MODE_TRIANGLES) {
        ctx.warn(element, "points/lines (mode " + std::to_string(prim.mode) + ") are not lightable surfaces; skipped");
        continue;
      }
      auto streams = isDraco ? decodeDracoPrimitive(ctx, d->second, element) : readAccessorStreams(ctx, prim, element);
      if (!streams) return streams.error();
      if (isDraco && streams->positions.empty()) return ctx.error(element, "Draco data has no POSITION attribute");
      auto built = buildPrimitive(ctx, prim, streams.value(), isDraco, element);
      if (!built) return built.error();
      if (isDraco) ++ctx.scene->stats.dracoPrimitives;
      mesh.primitives.push_back(std::move(built.value()));
    }
    ctx.scene->meshes.push_back(std::move(mesh));
  }
  return {};
}

}  // namespace glim::cook::detail
