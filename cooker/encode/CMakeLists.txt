# Lightmap encoding: SH luma + chroma into two RGBA8 images per page.
glim_add_library(glim_encode encode_lightmap.cpp)
target_link_libraries(glim_encode PUBLIC glim_radiosity glim_texels glim_glm)
