// A material's factors, texture transforms (KHR_texture_transform) and textures,
// set on a program through its link-time locations and units.
#pragma once

#include <glm/glm.hpp>

#include "runtime/format/level.h"
#include "runtime/gfx/program.h"
#include "runtime/gfx/state_cache.h"
#include "runtime/render/scene.h"

namespace glim::render {

// uv' = T(offset) · R(rotation) · S(scale) · uv.
glm::mat3 slotTransform(const format::TextureBinding& binding);

// `material` null: the default material (white, dielectric, rough).
void bindMaterial(const gfx::Program& program, const format::Material* material, const Scene& scene,
                  gfx::StateCache& cache);

}  // namespace glim::render
