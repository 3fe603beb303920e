# glim_gfx: the thin GL layer — feature level, GL object owners, embedded shader
# sources, permutation keys, programs with sampler-budget enforcement. Reads
# platform::DeviceCaps; knows nothing of device profiles or shadow tiers
# (runtime/quality).
glim_add_library(glim_gfx
  feature_level.cpp
  shader_key.cpp
  shader_library.cpp
  program.cpp)
target_link_libraries(glim_gfx PUBLIC glim_platform PRIVATE glim_shaders_gles2 glim_shaders_gl3)
