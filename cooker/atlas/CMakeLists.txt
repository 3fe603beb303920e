# Lightmap atlas: per-instance rectangles sized by area × density, MaxRects-packed into pages.
glim_add_library(glim_atlas rect_packer.cpp skyline_packer.cpp raster_packer.cpp atlas.cpp count_texels.cpp)
target_link_libraries(glim_atlas PUBLIC glim_glm)
