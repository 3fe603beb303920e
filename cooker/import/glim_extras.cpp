#include "cooker/import/glim_extras.h"

#include <filesystem>

#include "cooker/import/gltf_source.h"
#include "cooker/import/json_value.h"
#include "cooker/import/sky_image.h"

namespace glim::cook::detail {
namespace {

// The glim object inside extras, or nullptr; a non-object "glim" is an error.
Result<const tinygltf::Value*> glimObject(const tinygltf::Value& extras, const std::string& pointer) {
  const auto* g = member(extras, "glim");
  if (!g) return static_cast<const tinygltf::Value*>(nullptr);
  if (!g->IsObject()) return makeError(pointer + ": not an object");
  return g;
}

void warnUnknownKeys(const tinygltf::Value& obj, std::initializer_list<const char*> known, const std::string& pointer,
                     const ImportContext& ctx) {
  for (const auto& k : obj.Keys()) {
    bool ok = false;
    for (const char* n : known) ok |= k == n;
    if (!ok) ctx.warn(pointer + "/" + k, "unknown glim key; ignored");
  }
}

Result<glm::vec3> readRadiance(const tinygltf::Value& obj, const char* key, const std::string& pointer) {
  const auto* v = member(obj, key);
  if (!v) return makeError(pointer + "/" + key + ": missing");
  auto r = readVec3(*v, pointer + "/" + key);
  if (!r) return r.error();
  if (glm::any(glm::lessThan(r.value(), glm::vec3(0.0f)))) return makeError(pointer + "/" + key + ": negative radiance");
  return r.value();
}

Result<double> readPositive(const tinygltf::Value& obj, const char* key, const std::string& pointer) {
  const auto* v = member(obj, key);
  if (!v) return makeError(pointer + "/" + key + ": missing");
  auto n = readNumber(*v, pointer + "/" + key);
  if (!n) return n.error();
  if (n.value() <= 0) return makeError(pointer + "/" + key + ": must be positive");
  return n.value();
}

Status readSky(const tinygltf::Value& v, const std::string& p, const ImportContext& ctx) {
  Sky& sky = ctx.scene->sky;
  if (!v.IsObject()) return makeError(p + ": not an object");
  if (member(v, "radiance")) {
    auto r = readRadiance(v, "radiance", p);
    if (!r) return r.error();
    sky.type = SkyType::Constant;
    sky.radiance = r.value();
    warnUnknownKeys(v, {"radiance"}, p, ctx);
  } else if (member(v, "zenith") || member(v, "horizon") || member(v, "ground")) {
    auto z = readRadiance(v, "zenith", p);
    if (!z) return z.error();
    auto h = readRadiance(v, "horizon", p);
    if (!h) return h.error();
    auto g = readRadiance(v, "ground", p);
    if (!g) return g.error();
    sky.type = SkyType::Gradient;
    sky.zenith = z.value();
    sky.horizon = h.value();
    sky.ground = g.value();
    warnUnknownKeys(v, {"zenith", "horizon", "ground"}, p, ctx);
  } else if (const auto* im = member(v, "image")) {
    if (!im->IsString() || im->Get<std::string>().empty()) return makeError(p + "/image: not a file name");
    sky.type = SkyType::Image;
    sky.scale = 1.0f;
    if (member(v, "scale")) {
      auto s = readNumber(*member(v, "scale"), p + "/scale");
      if (!s) return s.error();
      if (s.value() < 0) return makeError(p + "/scale: negative");
      sky.scale = float(s.value());
    }
    warnUnknownKeys(v, {"image", "scale"}, p, ctx);
    const std::string name = decodeUri(im->Get<std::string>());
    sky.image = ctx.baseDir.empty() ? name : (std::filesystem::path(ctx.baseDir) / name).string();
    if (ctx.options.loadImages) {
      if (ctx.baseDir.empty()) return makeError(p + "/image: external file '" + name + "' not allowed when importing from memory");
      if (auto s = loadSkyImage(sky.image, sky); !s) return makeError(p + "/image: " + s.message());
    }
  } else {
    return makeError(p + ": needs radiance, zenith/horizon/ground, or image");
  }
  return {};
}

Result<ProbeVolume> readProbeVolume(const tinygltf::Value& v, const std::string& p) {
  if (!v.IsObject()) return makeError(p + ": not an object");
  ProbeVolume vol;
  const auto* mn = member(v, "min");
  const auto* mx = member(v, "max");
  if (!mn || !mx) return makeError(p + ": needs min and max");
  auto a = readVec3(*mn, p + "/min");
  if (!a) return a.error();
  auto b = readVec3(*mx, p + "/max");
  if (!b) return b.error();
  if (glm::any(glm::greaterThan(a.value(), b.value()))) return makeError(p + ": min is greater than max");
  vol.min = a.value();
  vol.max = b.value();
  if (member(v, "spacing")) {
    auto s = readPositive(v, "spacing", p);
    if (!s) return s.error();
    vol.spacing = float(s.value());
  }
  return vol;
}

Result<ShapeLight> readShapeLight(const tinygltf::Value& v, const std::string& p) {
  if (!v.IsObject()) return makeError(p + ": not an object");
  ShapeLight light;
  const auto* type = member(v, "type");
  if (!type || !type->IsString()) return makeError(p + "/type: missing or not a string");
  auto radiance = readRadiance(v, "radiance", p);
  if (!radiance) return radiance.error();
  light.radiance = radiance.value();
  const std::string t = type->Get<std::string>();
  if (t == "sphere") {
    light.type = ShapeType::Sphere;
    auto r = readPositive(v, "radius", p);
    if (!r) return r.error();
    light.radius = float(r.value());
  } else if (t == "box") {
    light.type = ShapeType::Box;
    const auto* size = member(v, "size");
    if (!size) return makeError(p + "/size: missing");
    auto s = readVec3(*size, p + "/size");
    if (!s) return s.error();
    if (glm::any(glm::lessThanEqual(s.value(), glm::vec3(0.0f)))) return makeError(p + "/size: must be positive");
    light.size = s.value();
  } else {
    return makeError(p + "/type: '" + t + "' is not sphere or box");
  }
  return light;
}

}  // namespace

Status readSceneExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx) {
  auto g = glimObject(extras, pointer);
  if (!g) return g.error();
  if (!g.value()) return {};
  const auto& glim = *g.value();
  warnUnknownKeys(glim, {"sky", "texelsPerMeter", "probes"}, pointer, ctx);
  if (const auto* sky = member(glim, "sky"))
    if (auto s = readSky(*sky, pointer + "/sky", ctx); !s) return s;
  if (member(glim, "texelsPerMeter")) {
    auto t = readPositive(glim, "texelsPerMeter", pointer);
    if (!t) return t.error();
    ctx.scene->texelsPerMeter = float(t.value());
  }
  if (const auto* probes = member(glim, "probes")) {
    const std::string p = pointer + "/probes";
    if (probes->IsArray()) {
      for (size_t i = 0; i < probes->ArrayLen(); ++i) {
        auto vol = readProbeVolume(probes->Get(int(i)), p + "/" + std::to_string(i));
        if (!vol) return vol.error();
        ctx.scene->probeVolumes.push_back(vol.value());
      }
    } else {
      auto vol = readProbeVolume(*probes, p);
      if (!vol) return vol.error();
      ctx.scene->probeVolumes.push_back(vol.value());
    }
  }
  return {};
}

Result<NodeExtras> readNodeExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx) {
  NodeExtras out;
  auto g = glimObject(extras, pointer);
  if (!g) return g.error();
  if (!g.value()) return out;
  const auto& glim = *g.value();
  warnUnknownKeys(glim, {"dynamic", "light", "lightmap", "texelsPerMeter"}, pointer, ctx);
  if (member(glim, "texelsPerMeter")) {
    auto t = readPositive(glim, "texelsPerMeter", pointer);
    if (!t) return t.error();
    if (!(t.value() <= 1e4)) return makeError(pointer + "/texelsPerMeter: must be at most 10000");
    out.texelsPerMeter = float(t.value());
  }
  if (const auto* d = member(glim, "dynamic")) {
    if (!d->IsBool()) return makeError(pointer + "/dynamic: not true or false");
    out.dynamic = d->Get<bool>();
  }
  if (const auto* l = member(glim, "lightmap")) {
    if (!l->IsBool()) return makeError(pointer + "/lightmap: not true or false");
    out.lightmap = l->Get<bool>();
  }
  if (const auto* l = member(glim, "light")) {
    auto light = readShapeLight(*l, pointer + "/light");
    if (!light) return light.error();
    out.light = light.value();
  }
  return out;
}

Status readMeshExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx, Mesh& mesh) {
  auto g = glimObject(extras, pointer);
  if (!g) return g.error();
  if (!g.value()) return {};
  const auto& glim = *g.value();
  warnUnknownKeys(glim, {"unwrap", "lightmap"}, pointer, ctx);
  for (const char* key : {"unwrap", "lightmap"}) {
    const auto* v = member(glim, key);
    if (!v) continue;
    if (!v->IsBool()) return makeError(pointer + "/" + key + ": not true or false");
    (std::string(key) == "unwrap" ? mesh.unwrap : mesh.lightmap) = v->Get<bool>();
  }
  return {};
}

Result<std::optional<SkinParams>> readMaterialExtras(const tinygltf::Value& extras, const std::string& pointer,
                                                     const ImportContext& ctx) {
  std::optional<SkinParams> out;
  auto g = glimObject(extras, pointer);
  if (!g) return g.error();
  if (!g.value()) return out;
  const auto& glim = *g.value();
  warnUnknownKeys(glim, {"skin"}, pointer, ctx);
  if (const auto* skin = member(glim, "skin")) {
    if (!skin->IsObject()) return makeError(pointer + "/skin: not an object");
    warnUnknownKeys(*skin, {"curvatureScale"}, pointer + "/skin", ctx);
    SkinParams params;
    if (member(*skin, "curvatureScale")) {
      auto k = readPositive(*skin, "curvatureScale", pointer + "/skin");
      if (!k) return k.error();
      params.curvatureScale = float(k.value());
    }
    out = params;
  }
  return out;
}

}  // namespace glim::cook::detail
