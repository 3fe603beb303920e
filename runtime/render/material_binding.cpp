#include "runtime/render/material_binding.h"

#include <cmath>

#include "runtime/gfx/commands.h"

namespace glim::render {

glm::mat3 slotTransform(const format::TextureBinding& b) {
  float c = std::cos(b.rotation), s = std::sin(b.rotation);
  // Columns of the 3x3 (glm is column-major); R = [c s; -s c] in the spec's row notation.
  glm::mat3 t(1.0f), r(1.0f), sc(1.0f);
  t[2] = glm::vec3(b.offset[0], b.offset[1], 1.0f);
  r[0] = glm::vec3(c, -s, 0.0f);
  r[1] = glm::vec3(s, c, 0.0f);
  sc[0][0] = b.scale[0];
  sc[1][1] = b.scale[1];
  return t * r * sc;
}

void bindMaterial(const gfx::Program& prog, const format::Material* m, const Scene& scene, gfx::StateCache& cache) {
  static const format::Material kDefault = [] {
    format::Material d;
    d.metallic = 0.0f;
    d.roughness = 1.0f;
    return d;
  }();
  const format::Material& mat = m ? *m : kDefault;
  const gfx::UniformLocations& u = prog.locations();
  gfx::setUniform(u.baseColor, glm::vec4(mat.baseColor[0], mat.baseColor[1], mat.baseColor[2], mat.baseColor[3]));
  gfx::setUniform(u.alphaCutoff, mat.alphaCutoff);
  gfx::setUniform(u.emissive, glm::vec3(mat.emissive[0], mat.emissive[1], mat.emissive[2]));
  gfx::setUniform(u.metalRough, glm::vec2(mat.metallic, mat.roughness));
  const format::TextureSlot slots[5] = {format::kSlotBaseColor, format::kSlotMetallicRoughness, format::kSlotNormal,
                                        format::kSlotOcclusion, format::kSlotEmissive};
  for (int i = 0; i < 5; ++i) {
    const format::TextureBinding& b = mat.slots[slots[i]];
    const int unit = prog.units().slot[i];
    if (b.texture >= scene.textures.size() || unit < 0) continue;
    cache.bindTexture(unit, scene.textures[b.texture].get());
    gfx::setUniform(u.slotXform[i], slotTransform(b));
  }
  gfx::setUniform(u.normalScale, mat.slots[format::kSlotNormal].strength);
  gfx::setUniform(u.occlusionStrength, mat.slots[format::kSlotOcclusion].strength);
}

}  // namespace glim::render
