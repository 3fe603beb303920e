# The GL3 feature level's own files: the GLSL 330 core prelude (and any GL3-only
# stage, none today); every shared stage comes from shaders_gles2/ (README.md).
include(${PROJECT_SOURCE_DIR}/shaders_gles2/embed_shaders.cmake)
glim_embed_shaders(glim_shaders_gl3 gl3 ${CMAKE_CURRENT_SOURCE_DIR})
