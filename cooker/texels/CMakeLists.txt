# Lightmap texels: conservative rasterisation of lightmap UVs, back-face validity, dilation.
glim_add_library(glim_texels texels.cpp)
target_link_libraries(glim_texels PUBLIC glim_atlas glim_capture glim_parallel glim_glm)
