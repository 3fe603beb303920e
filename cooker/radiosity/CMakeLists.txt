# Radiosity passes: emitters, analytic lights + bounces, accumulation into SH L1 per texel.
glim_add_library(glim_radiosity radiosity.cpp bounce_convergence.cpp direct_light.cpp surface_material.cpp metal_environment.cpp)
target_link_libraries(glim_radiosity PUBLIC glim_texels glim_capture glim_atlas glim_glm PRIVATE glim_parallel glim_envmap)
