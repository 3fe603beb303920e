# Every shared shader source (both feature levels' stages and includes), written
# to the ESSL 1.00 floor, and the GLES2 prelude; shaders_gl3/ adds the GL3
# prelude (README.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake)
glim_embed_shaders(glim_shaders_gles2 gles2 ${CMAKE_CURRENT_SOURCE_DIR})
