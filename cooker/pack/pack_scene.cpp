#include "cooker/pack/pack_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "cooker/envmap/prefilter_sky.h"
#include "cooker/pack/mip_chain.h"
#include "cooker/skin/mesh_curvature.h"
#include "cooker/skin/runtime_lut.h"
#include "cooker/pack/split_primitive.h"
#include "cooker/pack/target_profile.h"

namespace glim::pack {

using namespace format;

namespace {

std::string str(uint64_t v) { return std::to_string(v); }

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::array<float, 16> toArray(const glm::mat4& m) {
  std::array<float, 16> a{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a[static_cast<size_t>(c * 4 + r)] = m[c][r];
  return a;
}

class ScenePacker {
 public:
  ScenePacker(const cook::Scene& scene, const PackOptions& opts)
      : scene_(scene), opts_(opts), profile_(targetProfile(opts.target)), name_(baseName(scene.sourcePath)) {
    if (name_.empty()) name_ = "scene";
  }

  const std::vector<uint32_t>& levelInstanceOf() const { return levelInstanceOf_; }

  Result<Level> run() {
    level_.target = opts_.target;
    materials();
    if (auto st = meshes(); !st) return st.error();
    instances();
    cameras();
    sun();
    if (auto st = environment(); !st) return st.error();
    meta();
    return std::move(level_);
  }

 private:
  void warn(const std::string& w) { level_.meta.entries.emplace_back("warning", w); }

  // One Texture per (image, colour space): an image used both as colour and as data gets two.
  uint32_t texture(const cook::TextureRef& ref, ColorSpace cs, const std::string& what) {
    if (!ref.valid()) return kNone;
    if (static_cast<size_t>(ref.image) >= scene_.images.size()) {
      warn(what + ": image " + str(static_cast<uint64_t>(ref.image)) + " does not exist; slot left empty");
      return kNone;
    }
    const cook::Image& img = scene_.images[static_cast<size_t>(ref.image)];
    if (!img.loaded() || img.width <= 0 || img.height <= 0 ||
        img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4) {
      warn(what + ": image '" + (img.uri.empty() ? img.name : img.uri) + "' was not decoded; slot left empty");
      return kNone;
    }
    const auto key = std::make_pair(ref.image, cs);
    if (auto it = textureOf_.find(key); it != textureOf_.end()) return it->second;
    MipChain chain = buildMipChain(img.rgba.data(), static_cast<uint32_t>(img.width),
                                   static_cast<uint32_t>(img.height), cs == ColorSpace::Srgb, profile_.maxTextureSize);
    Texture t;
    t.name = img.name.empty() ? baseName(img.uri) : img.name;
    t.width = chain.width;
    t.height = chain.height;
    t.mipCount = chain.mipCount;
    t.colorSpace = cs;
    t.rgba = std::move(chain.rgba);
    const auto index = static_cast<uint32_t>(level_.textures.size());
    level_.textures.push_back(std::move(t));
    textureOf_.emplace(key, index);
    return index;
  }

  TextureBinding binding(const cook::TextureRef& ref, ColorSpace cs, const std::string& what) {
    TextureBinding b;
    b.texture = texture(ref, cs, what);
    b.texCoord = static_cast<uint32_t>(std::clamp(ref.texCoord, 0, 1));
    b.strength = ref.scale;
    if (ref.transform) {
      b.offset = {ref.transform->offset.x, ref.transform->offset.y};
      b.scale = {ref.transform->scale.x, ref.transform->scale.y};
      b.rotation = ref.transform->rotation;
      if (ref.transform->texCoord >= 0) b.texCoord = static_cast<uint32_t>(std::clamp(ref.transform->texCoord, 0, 1));
    }
    if (ref.texCoord > 1) warn(what + ": TEXCOORD_" + str(static_cast<uint64_t>(ref.texCoord)) + " is not kept; uses TEXCOORD_1");
    return b;
  }

  void materials() {
    for (size_t i = 0; i < scene_.materials.size(); ++i) {
      const cook::Material& src = scene_.materials[i];
      const std::string what = name_ + ": material " + str(i) + " '" + src.name + "'";
      Material m;
      m.name = src.name;
      const bool skin = src.skin && opts_.skin;
      m.flags = (src.doubleSided ? kMatDoubleSided : 0u) | (skin ? kMatSkin : 0u);
      m.alphaMode = static_cast<AlphaMode>(static_cast<uint32_t>(src.alphaMode));
      m.alphaCutoff = src.alphaCutoff;
      m.baseColor = {src.baseColorFactor.r, src.baseColorFactor.g, src.baseColorFactor.b, src.baseColorFactor.a};
      m.emissive = {src.emissive.r, src.emissive.g, src.emissive.b};
      m.metallic = src.metallicFactor;
      m.roughness = src.roughnessFactor;
      m.skinCurvatureScale = skin ? src.skin->curvatureScale : 1.0f;
      m.slots[kSlotBaseColor] = binding(src.baseColorTexture, ColorSpace::Srgb, what + " baseColor");
      m.slots[kSlotMetallicRoughness] = binding(src.metallicRoughnessTexture, ColorSpace::Linear, what + " metallicRoughness");
      m.slots[kSlotNormal] = binding(src.normalTexture, ColorSpace::Linear, what + " normal");
      m.slots[kSlotOcclusion] = binding(src.occlusionTexture, ColorSpace::Linear, what + " occlusion");
      m.slots[kSlotEmissive] = binding(src.emissiveTexture, ColorSpace::Srgb, what + " emissive");
      if (skin) level_.skins.push_back({static_cast<uint32_t>(i), src.skin->curvatureScale, 2.0f, 16.0f});
      level_.materials.push_back(std::move(m));
    }
    skinLut();
  }

  // The direct-term LUT of the runtime's comparison permutation (GLIM_SKIN_LUT),
  // one texture shared by every SKIN record (one profile for all skin materials).
  void skinLut() {
    if (level_.skins.empty()) return;
    const cook::skin::RuntimeLut lut = cook::skin::buildRuntimeDirectLut(cook::skin::dEonLuebkeProfile());
    Texture t;
    t.name = "skin_direct_lut";
    t.width = lut.width;
    t.height = lut.height;
    t.mipCount = 1;
    t.colorSpace = ColorSpace::Linear;
    t.rgba = lut.rgba;
    const auto index = static_cast<uint32_t>(level_.textures.size());
    level_.textures.push_back(std::move(t));
    for (SkinProfile& s : level_.skins) s.lutTexture = index;
  }

  Status meshes() {
    QuantiseOptions q;
    q.positionErrorBound = opts_.positionErrorBound;
    q.uv0ErrorBound = 1.0f / (8.0f * static_cast<float>(profile_.maxTextureSize));
    q.uv1ErrorBound = 1.0f / (8.0f * static_cast<float>(profile_.maxLightmapPage));
    q.allowIndices32 = profile_.indices32;
    meshOf_.assign(scene_.meshes.size(), kNone);
    for (size_t i = 0; i < scene_.meshes.size(); ++i) {
      const cook::Mesh& src = scene_.meshes[i];
      const std::string what = name_ + ": mesh " + str(i) + " '" + src.name + "'";
      Mesh m;
      m.name = src.name;
      cook::Bounds bounds;
      for (size_t k = 0; k < src.primitives.size(); ++k) {
        const cook::Primitive& p = src.primitives[k];
        const std::string pwhat = what + " primitive " + str(k);
        if (p.positions.empty() || p.indices.size() < 3) {
          warn(pwhat + ": no triangles; dropped");
          continue;
        }
        for (uint32_t v : p.indices) {
          if (v >= p.positions.size()) {
            return makeError(pwhat + ": index " + str(v) + " out of range (" + str(p.positions.size()) + " vertices)");
          }
        }
        const uint32_t material =
            p.material >= 0 && static_cast<size_t>(p.material) < scene_.materials.size() ? static_cast<uint32_t>(p.material) : kNone;
        const std::vector<float> curvature = skinCurvature(p, pwhat);
        std::vector<PrimitivePart> parts;
        if (!profile_.indices32 && p.positions.size() > kMaxVertices16) {
          if (!opts_.splitLargePrimitives) {
            return makeError(pwhat + ": " + str(p.positions.size()) + " vertices exceed the " + str(kMaxVertices16) +
                             " that 16-bit indices address on target " + profile_.name +
                             " (GLES2 without OES_element_index_uint)");
          }
          parts = splitPrimitive(p, kMaxVertices16);
          warn(pwhat + ": " + str(p.positions.size()) + " vertices split into " + str(parts.size()) +
               " parts for 16-bit indices");
        } else {
          parts.push_back(PrimitivePart{p, {}});
        }
        for (const auto& part : parts) {
          for (const auto& v : part.primitive.positions) bounds.extend(v);
          std::vector<float> partCurvature = curvature;
          if (!curvature.empty() && !part.sourceVertex.empty()) {
            partCurvature.clear();
            for (uint32_t sv : part.sourceVertex) partCurvature.push_back(curvature[sv]);
          }
          m.primitives.push_back(quantisePrimitive(part.primitive, material, q, partCurvature));
        }
      }
      if (m.primitives.empty()) {
        warn(what + ": no drawable primitives; mesh and its instances dropped");
        continue;
      }
      m.boundsMin = {bounds.min.x, bounds.min.y, bounds.min.z};
      m.boundsMax = {bounds.max.x, bounds.max.y, bounds.max.z};
      meshOf_[i] = static_cast<uint32_t>(level_.meshes.size());
      level_.meshes.push_back(std::move(m));
    }
    return {};
  }

  // The skin curvature attribute, for primitives whose material is skin; computed
  // on the whole primitive before any split so the estimate sees no cut.
  std::vector<float> skinCurvature(const cook::Primitive& p, const std::string& what) {
    if (p.material < 0 || static_cast<size_t>(p.material) >= scene_.materials.size()) return {};
    const auto& skin = scene_.materials[static_cast<size_t>(p.material)].skin;
    if (!skin || !opts_.skin) return {};
    auto c = cook::skin::computeSkinCurvature(p, *skin, what);
    if (c) return std::move(*c);
    warn(what + ": no skin curvature: " + c.message());
    return {};
  }

  void instances() {
    levelInstanceOf_.assign(scene_.instances.size(), kNone);
    for (size_t si = 0; si < scene_.instances.size(); ++si) {
      const cook::Instance& src = scene_.instances[si];
      if (src.mesh < 0 || static_cast<size_t>(src.mesh) >= meshOf_.size() || meshOf_[static_cast<size_t>(src.mesh)] == kNone) {
        continue;  // its mesh was dropped (warned above)
      }
      levelInstanceOf_[si] = static_cast<uint32_t>(level_.instances.size());
      Instance inst;
      inst.name = src.name;
      inst.mesh = meshOf_[static_cast<size_t>(src.mesh)];
      // No bake yet: no lightmap pages, so statics are probe-lit until one runs (meta says so).
      inst.lighting = src.dynamic ? InstanceLighting::Dynamic : InstanceLighting::ProbeLitStatic;
      inst.transform = toArray(src.transform);
      inst.materials.assign(level_.meshes[inst.mesh].primitives.size(), kNone);
      level_.instances.push_back(std::move(inst));
      lightmappable_ += src.lightmapped ? 1 : 0;
    }
  }

  void cameras() {
    for (const cook::Camera& src : scene_.cameras) {
      Camera c;
      c.name = src.name;
      c.projection = src.perspective ? CameraProjection::Perspective : CameraProjection::Orthographic;
      c.yfov = src.yfov;
      c.aspect = src.aspect;
      c.znear = src.znear;
      c.zfar = src.zfar;
      c.xmag = src.xmag;
      c.ymag = src.ymag;
      c.transform = toArray(src.transform);
      level_.cameras.push_back(std::move(c));
    }
  }

  void sun() {
    const cook::PunctualLight* s = scene_.sun();
    if (s == nullptr) return;
    const float len = glm::length(s->direction);
    if (!(len > 0.0f) || !std::isfinite(len)) {
      warn(name_ + ": sun '" + s->name + "' has no direction; not kept");
      return;
    }
    const glm::vec3 d = s->direction / len;
    level_.hasStaticShadow = true;
    level_.staticShadow.sunDirection = {d.x, d.y, d.z};
    level_.staticShadow.sunColor = {s->color.r, s->color.g, s->color.b};
    level_.staticShadow.sunIntensity = s->intensity;
    level_.staticShadow.dfGridSamples = 0;  // 0: the distance field has not been baked
    level_.staticShadow.shadowMapSize = 0;
  }

  static const char* skyTypeName(cook::SkyType t) {
    switch (t) {
      case cook::SkyType::None: return "none";
      case cook::SkyType::Constant: return "constant";
      case cook::SkyType::Gradient: return "gradient";
      case cook::SkyType::Image: return "image";
    }
    return "?";
  }

  // The sky, GGX-prefiltered for image-based specular and the backdrop (ENVM).
  Status environment() {
    if (scene_.sky.type == cook::SkyType::None) {
      environmentReason_ = "not baked: the scene has no sky";
      return {};
    }
    if (!opts_.environment) {
      environmentReason_ = "not baked: left out by the bake plan";
      return {};
    }
    envmap::EnvironmentOptions eo;
    eo.size = opts_.environmentSize > 0 ? opts_.environmentSize : profile_.environmentSize;
    eo.ggxSamples = opts_.environmentSamples;
    eo.threads = opts_.threads;
    auto env = envmap::prefilterSky(scene_.sky, eo);
    if (!env) return makeError(name_ + ": sky: " + env.message());
    level_.hasEnvironment = true;
    level_.environment = std::move(*env);
    std::string levels;
    for (float r : eo.roughness) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%s%g", levels.empty() ? "" : " ", static_cast<double>(r));
      levels += buf;
    }
    char range[32];
    std::snprintf(range, sizeof range, "%g", static_cast<double>(level_.environment.rgbmRange));
    environmentReason_ = std::string("prefiltered ") + skyTypeName(scene_.sky.type) + " sky: " + str(eo.size) + "x" +
                         str(eo.size) + " octahedral, " + str(eo.roughness.size()) + " GGX roughness levels (" +
                         levels + "), " + str(eo.ggxSamples) + " samples per texel, RGBM8 range " + range;
    return {};
  }

  void meta() {
    Meta& m = level_.meta;
    m.bakedEffects = 0;
    m.texelsPerMeter = scene_.texelsPerMeter.value_or(0.0f);
    auto& e = m.entries;
    e.insert(e.begin(), {{"source", name_},
                         {"target", profile_.name},
                         {"shaderDialects", dialectNames(profile_.shaderDialects)},
                         {"maxTextureSize", str(profile_.maxTextureSize)},
                         {"maxLightmapPage", str(profile_.maxLightmapPage)},
                         {"indices", profile_.indices32 ? "16/32-bit" : "16-bit only"},
                         {"lighting", "not baked: glimcook pack cooks geometry only (" + str(lightmappable_) +
                                          " instances are lightmappable)"},
                         {"probes", "not baked: glimcook pack cooks geometry only"},
                         {"staticShadow", scene_.sun() ? "not baked: sun direction kept, no distance field"
                                                       : "not baked: the scene has no directional light"},
                         {"environment", environmentReason_}});
  }

  const cook::Scene& scene_;
  const PackOptions& opts_;
  const TargetProfile& profile_;
  std::string name_;
  Level level_;
  std::map<std::pair<int, ColorSpace>, uint32_t> textureOf_;
  std::vector<uint32_t> meshOf_;
  size_t lightmappable_ = 0;
  std::string environmentReason_;
  std::vector<uint32_t> levelInstanceOf_;
};

}  // namespace

Result<Level> packScene(const cook::Scene& scene, const PackOptions& options, std::vector<uint32_t>* levelInstanceOf) {
  ScenePacker packer(scene, options);
  Result<Level> level = packer.run();
  if (level.ok() && levelInstanceOf) *levelInstanceOf = packer.levelInstanceOf();
  return level;
}

}  // namespace glim::pack
