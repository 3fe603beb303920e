# The sky environment map: GGX-prefiltered octahedral RGBM levels for the ENVM section.
glim_add_library(glim_envmap prefilter_sky.cpp)
target_link_libraries(glim_envmap PUBLIC glim_format glim_math glim_glm PRIVATE glim_parallel)
