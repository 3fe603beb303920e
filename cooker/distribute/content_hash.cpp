#include "cooker/distribute/content_hash.h"

#include <xxhash.h>

namespace glim::distribute {

Hasher::Hasher() : state_(XXH3_createState()) { XXH3_64bits_reset(static_cast<XXH3_state_t*>(state_)); }
Hasher::~Hasher() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

Hasher& Hasher::bytes(const void* data, size_t size) {
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), data, size);
  return *this;
}

uint64_t Hasher::digest() const { return XXH3_64bits_digest(static_cast<const XXH3_state_t*>(state_)); }

namespace {

void addTexture(Hasher& h, const cook::TextureRef& t) {
  h.pod(t.image).pod(t.texCoord).pod(t.scale).pod(uint8_t(t.transform.has_value()));
  if (t.transform) h.pod(t.transform->offset).pod(t.transform->scale).pod(t.transform->rotation).pod(t.transform->texCoord);
}

}  // namespace

uint64_t geometryKey(const cook::Scene& scene) {
  Hasher h;
  h.text("geometry");
  h.pod(uint64_t(scene.meshes.size()));
  for (const cook::Mesh& m : scene.meshes) {
    h.pod(uint64_t(m.primitives.size()));
    for (const cook::Primitive& p : m.primitives) {
      h.array(p.positions).array(p.normals).array(p.tangents).array(p.uv0).array(p.uv1).array(p.indices);
      h.pod(p.material);
    }
    h.pod(uint8_t(m.lightmapGrid.has_value()));
    if (m.lightmapGrid) h.pod(m.lightmapGrid->width).pod(m.lightmapGrid->height).pod(m.lightmapGrid->texelsPerUnit);
  }
  h.pod(uint64_t(scene.instances.size()));
  for (const cook::Instance& i : scene.instances)
    h.pod(i.mesh).pod(i.transform).pod(uint8_t(i.dynamic)).pod(uint8_t(i.lightmapped));
  h.pod(uint64_t(scene.shapeLights.size()));
  for (const cook::ShapeLight& l : scene.shapeLights) h.pod(uint8_t(l.type)).pod(l.radius).pod(l.size).pod(l.transform);
  h.pod(uint64_t(scene.materials.size()));
  for (const cook::Material& m : scene.materials) h.pod(uint8_t(m.doubleSided)).pod(uint8_t(m.alphaMode)).pod(m.alphaCutoff);
  h.pod(uint8_t(scene.texelsPerMeter.has_value())).pod(scene.texelsPerMeter.value_or(0.0f));
  h.pod(uint64_t(scene.probeVolumes.size()));
  for (const cook::ProbeVolume& v : scene.probeVolumes) h.pod(v.min).pod(v.max).pod(v.spacing);
  return h.digest();
}

uint64_t materialsKey(const cook::Scene& scene) {
  Hasher h;
  h.text("materials");
  std::vector<uint8_t> used(scene.images.size(), 0);
  h.pod(uint64_t(scene.materials.size()));
  for (const cook::Material& m : scene.materials) {
    h.pod(m.baseColorFactor).pod(m.metallicFactor).pod(m.roughnessFactor).pod(m.emissive);
    for (const cook::TextureRef* t : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture,
                                      &m.occlusionTexture, &m.emissiveTexture}) {
      addTexture(h, *t);
      if (t->image >= 0 && size_t(t->image) < used.size()) used[size_t(t->image)] = 1;
    }
    h.pod(uint8_t(m.alphaMode)).pod(m.alphaCutoff).pod(uint8_t(m.doubleSided)).pod(uint8_t(m.skin.has_value()));
    if (m.skin) h.pod(m.skin->curvatureScale);
  }
  for (size_t i = 0; i < scene.images.size(); ++i)
    if (used[i]) h.pod(uint64_t(i)).pod(scene.images[i].width).pod(scene.images[i].height).array(scene.images[i].rgba);
  return h.digest();
}

uint64_t lightsKey(const cook::Scene& scene) {
  Hasher h;
  h.text("lights");
  h.pod(uint64_t(scene.lights.size()));
  for (const cook::PunctualLight& l : scene.lights)
    h.pod(uint8_t(l.type)).pod(l.color).pod(l.intensity).pod(l.range).pod(l.innerConeAngle).pod(l.outerConeAngle)
        .pod(l.position).pod(l.direction);
  h.pod(uint64_t(scene.shapeLights.size()));
  for (const cook::ShapeLight& l : scene.shapeLights) h.pod(l.radiance);
  return h.digest();
}

uint64_t skyKey(const cook::Scene& scene) {
  Hasher h;
  h.text("sky");
  const cook::Sky& s = scene.sky;
  h.pod(uint8_t(s.type)).pod(s.radiance).pod(s.zenith).pod(s.horizon).pod(s.ground).pod(s.scale);
  h.pod(s.imageWidth).pod(s.imageHeight).array(s.imageRgb);
  return h.digest();
}

}  // namespace glim::distribute
