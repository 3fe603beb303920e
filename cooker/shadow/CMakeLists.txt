# Static shadow: whole-level shadow map (CPU rasteriser) and the per-texel distance field.
glim_add_library(glim_shadow shadow_map.cpp distance_field.cpp)
target_link_libraries(glim_shadow PUBLIC glim_texels glim_capture glim_format glim_glm glim_math
                      PRIVATE glim_report glim_parallel)
