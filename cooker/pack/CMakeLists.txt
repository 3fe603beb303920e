# The .glim writer and the Scene -> Level conversion.
glim_add_library(glim_pack encode_level.cpp write_level_file.cpp target_profile.cpp mip_chain.cpp
  quantise_primitive.cpp split_primitive.cpp pack_scene.cpp)
target_link_libraries(glim_pack PUBLIC glim_format glim_math glim_glm)

if(GLIM_FUZZ)
  target_compile_options(glim_pack PRIVATE -fsanitize=fuzzer-no-link)
endif()
