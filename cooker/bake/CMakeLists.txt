# The lightmap bake pipeline: pack -> atlas -> texels -> radiosity -> encode -> Level.
glim_add_library(glim_bake bake_level.cpp estimate.cpp sweep.cpp)
target_link_libraries(glim_bake PUBLIC glim_sweep_report glim_plan glim_pack glim_radiosity glim_encode glim_seams PRIVATE glim_probes glim_shadow glim_report glim_atlas glim_texels glim_capture glim_gl_capture)
