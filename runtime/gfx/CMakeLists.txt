# glim_gfx: the thin GL backend under the renderer — feature level, GL object
# owners, textures and render targets from descriptions, geometry, the GPU timer,
# the state cache, embedded shader sources, permutation keys, programs with their
# uniforms resolved at link time. Reads platform::DeviceCaps; knows nothing of
# device profiles or shadow tiers (runtime/quality).
glim_add_library(glim_gfx
  feature_level.cpp
  shader_key.cpp
  shader_library.cpp
  program.cpp
  texture.cpp
  geometry.cpp
  timer.cpp
  state_cache.cpp
  commands.cpp)
target_link_libraries(glim_gfx PUBLIC glim_platform glim_glm PRIVATE glim_shaders_gles2 glim_shaders_gl3)
