# glim_level_writer: Level -> .glim bytes -> an atomically written file.
# glim_pack: the Scene -> Level conversion for a target, plus the writer.
glim_add_library(glim_level_writer encode_level.cpp write_level_file.cpp)
target_link_libraries(glim_level_writer PUBLIC glim_format)

glim_add_library(glim_pack target_profile.cpp mip_chain.cpp quantise_primitive.cpp split_primitive.cpp pack_scene.cpp)
target_link_libraries(glim_pack PUBLIC glim_level_writer glim_format glim_math glim_glm PRIVATE glim_envmap)
# Skin materials get the per-vertex curvature attribute and the direct-term LUT from cooker/skin.
target_link_libraries(glim_pack PRIVATE glim_skin)

if(GLIM_FUZZ)
  target_compile_options(glim_level_writer PRIVATE -fsanitize=fuzzer-no-link)
endif()
