// The fixed-function state each pass draws with (gfx::StateCache applies them;
// tests/render/state_cache_test.cpp checks that GL holds them after each pass).
#pragma once

#include "runtime/gfx/state_cache.h"

namespace glim::render {

// The dynamic shadow map's casters: depth-tested, both faces (single-sided casters cast too).
inline constexpr gfx::PipelineState kShadowCasterState{false, true, true, GL_LEQUAL, false, GL_CCW};
// Full-screen passes (the ESM blur, the sky backdrop): no depth test, no culling.
inline constexpr gfx::PipelineState kFullscreenState{false, false, true, GL_LEQUAL, false, GL_CCW};
// Opaque and masked surfaces; `cullFace` off for double-sided materials, `frontFace`
// CW for mirrored instances.
inline constexpr gfx::PipelineState kOpaqueState{false, true, true, GL_LEQUAL, true, GL_CCW};
// Blended surfaces: over, depth-tested, no depth writes.
inline constexpr gfx::PipelineState kBlendState{true, true, false, GL_LEQUAL, true, GL_CCW};
// Left behind by a frame: what the next user of the context may assume.
inline constexpr gfx::PipelineState kEndOfFrameState{false, true, true, GL_LEQUAL, true, GL_CCW};

}  // namespace glim::render
