#include "cooker/import/materials.h"

#include <cmath>

#include "cooker/import/glim_extras.h"
#include "cooker/import/json_value.h"

namespace glim::cook::detail {
namespace {

Result<TextureTransform> readTextureTransform(const tinygltf::Value& v, const std::string& pointer) {
  TextureTransform t;
  if (!v.IsObject()) return makeError(pointer + ": not an object");
  if (const auto* o = member(v, "offset")) {
    auto r = readVec2(*o, pointer + "/offset");
    if (!r) return r.error();
    t.offset = r.value();
  }
  if (const auto* s = member(v, "scale")) {
    auto r = readVec2(*s, pointer + "/scale");
    if (!r) return r.error();
    t.scale = r.value();
  }
  if (const auto* r = member(v, "rotation")) {
    auto n = readNumber(*r, pointer + "/rotation");
    if (!n) return n.error();
    t.rotation = float(n.value());
  }
  if (const auto* c = member(v, "texCoord")) {
    if (!c->IsInt() || c->GetNumberAsInt() < 0) return makeError(pointer + "/texCoord: not a non-negative integer");
    t.texCoord = c->GetNumberAsInt();
  }
  return t;
}

// One texture slot: index checked, transform honoured, what glim cannot honour warned about.
Result<TextureRef> readTextureRef(const ImportContext& ctx, int textureIndex, int texCoord,
                                  const tinygltf::ExtensionMap& extensions, const std::string& pointer) {
  TextureRef ref;
  if (textureIndex < 0) return ref;
  const auto& model = *ctx.model;
  if (size_t(textureIndex) >= model.textures.size())
    return ctx.error(pointer, "texture " + std::to_string(textureIndex) + " does not exist");
  const int source = model.textures[size_t(textureIndex)].source;
  if (source < 0) {
    ctx.warn(pointer, "texture " + std::to_string(textureIndex) + " has no core image source; the factor is used");
    return ref;
  }
  if (size_t(source) >= ctx.scene->images.size())
    return ctx.error("texture " + std::to_string(textureIndex), "image " + std::to_string(source) + " does not exist");
  ref.image = source;
  ref.texCoord = texCoord;
  for (const auto& [name, value] : extensions) {
    if (name == "KHR_texture_transform") {
      auto t = readTextureTransform(value, pointer + "/extensions/KHR_texture_transform");
      if (!t) return ctx.prefixed(t.error());
      ref.transform = t.value();
    } else {
      ctx.warn(pointer, "extension " + name + " is not honoured");
    }
  }
  const int uvSet = ref.transform && ref.transform->texCoord >= 0 ? ref.transform->texCoord : ref.texCoord;
  if (uvSet > 1) ctx.warn(pointer, "uses TEXCOORD_" + std::to_string(uvSet) + ", which glim does not import");
  // Undecodable images were warned about already; without pixels the factor is what is left.
  if (ctx.options.loadImages && !ctx.scene->images[size_t(source)].loaded()) ref.image = -1;
  return ref;
}

Status readMaterial(const ImportContext& ctx, const tinygltf::Material& gm, size_t index, Material& out) {
  const std::string el = "material " + std::to_string(index);
  const std::string ptr = "/materials/" + std::to_string(index);
  out.name = gm.name;
  const auto& pbr = gm.pbrMetallicRoughness;
  if (auto s = checkNumbers(pbr.baseColorFactor, 4, el + " baseColorFactor"); !s) return ctx.prefixed(s.error());
  out.baseColorFactor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                  float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
  if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
    return ctx.error(el, "metallicFactor/roughnessFactor not finite");
  out.metallicFactor = float(pbr.metallicFactor);
  out.roughnessFactor = float(pbr.roughnessFactor);

  glm::vec3 emissive(0.0f);
  if (!gm.emissiveFactor.empty()) {
    if (auto s = checkNumbers(gm.emissiveFactor, 3, el + " emissiveFactor"); !s) return ctx.prefixed(s.error());
    emissive = glm::vec3(float(gm.emissiveFactor[0]), float(gm.emissiveFactor[1]), float(gm.emissiveFactor[2]));
  }
  float strength = 1.0f;
  for (const auto& [name, value] : gm.extensions) {
    if (name == "KHR_materials_emissive_strength") {
      const auto* s = member(value, "emissiveStrength");
      if (s) {
        auto n = readNumber(*s, ptr + "/extensions/KHR_materials_emissive_strength/emissiveStrength");
        if (!n) return ctx.prefixed(n.error());
        if (n.value() < 0) return ctx.error(ptr + "/extensions/KHR_materials_emissive_strength/emissiveStrength", "negative");
        strength = float(n.value());
      }
    } else {
      ctx.warn(el, "extension " + name + " is not honoured");
    }
  }
  out.emissive = emissive * strength;

  struct Slot { const char* name; int index; int texCoord; const tinygltf::ExtensionMap* ext; TextureRef* ref; };
  const Slot slots[] = {
      {"pbrMetallicRoughness/baseColorTexture", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
       &pbr.baseColorTexture.extensions, &out.baseColorTexture},
      {"pbrMetallicRoughness/metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
       pbr.metallicRoughnessTexture.texCoord, &pbr.metallicRoughnessTexture.extensions, &out.metallicRoughnessTexture},
      {"normalTexture", gm.normalTexture.index, gm.normalTexture.texCoord, &gm.normalTexture.extensions, &out.normalTexture},
      {"occlusionTexture", gm.occlusionTexture.index, gm.occlusionTexture.texCoord, &gm.occlusionTexture.extensions,
       &out.occlusionTexture},
      {"emissiveTexture", gm.emissiveTexture.index, gm.emissiveTexture.texCoord, &gm.emissiveTexture.extensions,
       &out.emissiveTexture},
  };
  for (const Slot& s : slots) {
    auto ref = readTextureRef(ctx, s.index, s.texCoord, *s.ext, ptr + "/" + s.name);
    if (!ref) return ref.error();
    *s.ref = ref.value();
  }
  if (!std::isfinite(gm.normalTexture.scale) || !std::isfinite(gm.occlusionTexture.strength))
    return ctx.error(el, "normalTexture.scale/occlusionTexture.strength not finite");
  out.normalTexture.scale = float(gm.normalTexture.scale);
  out.occlusionTexture.scale = float(gm.occlusionTexture.strength);

  if (gm.alphaMode == "OPAQUE") out.alphaMode = AlphaMode::Opaque;
  else if (gm.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
  else if (gm.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
  else return ctx.error(ptr + "/alphaMode", "'" + gm.alphaMode + "' is not OPAQUE, MASK or BLEND");
  if (!std::isfinite(gm.alphaCutoff)) return ctx.error(ptr + "/alphaCutoff", "not finite");
  out.alphaCutoff = float(gm.alphaCutoff);
  out.doubleSided = gm.doubleSided;

  auto skin = readMaterialExtras(extrasFromJson(gm.extras_json_string), ptr + "/extras/glim", ctx);
  if (!skin) return ctx.prefixed(skin.error());
  out.skin = skin.value();
  return {};
}

}  // namespace

Status importMaterials(const ImportContext& ctx) {
  const auto& model = *ctx.model;
  for (size_t i = 0; i < model.materials.size(); ++i) {
    Material m;
    if (auto s = readMaterial(ctx, model.materials[i], i, m); !s) return s;
    ctx.scene->materials.push_back(std::move(m));
  }
  return {};
}

}  // namespace glim::cook::detail
