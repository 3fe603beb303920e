# The bake plan: presets, the option table (parser, validation, --help), effect decisions with reasons.
glim_add_library(glim_plan bake_plan.cpp option_table.cpp light_overrides.cpp lightmap_policy.cpp)
target_link_libraries(glim_plan PUBLIC glim_import glim_pack glim_glm glim_unwrap glim_atlas PRIVATE glim_seam_edges Eigen3::Eigen)
