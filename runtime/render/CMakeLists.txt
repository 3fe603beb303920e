# glim_render: the forward renderer over glim_gfx — the scene upload, the
# passes (dynamic shadow map, sky, surfaces) and the pure draw decisions
# (draw_key, exposure) that are tested without GL.
glim_add_library(glim_render
  renderer.cpp
  scene.cpp
  shadow_pass.cpp
  material_binding.cpp
  draw_key.cpp
  exposure.cpp
  view_setup.cpp)
target_link_libraries(glim_render PUBLIC glim_gfx glim_format glim_math glim_quality glim_glm)
