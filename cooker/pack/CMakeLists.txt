# The .glim writer and the Scene -> Level conversion.
glim_add_library(glim_pack encode_level.cpp)
target_link_libraries(glim_pack PUBLIC glim_format glim_math)
if(GLIM_FUZZ)
  target_compile_options(glim_pack PRIVATE -fsanitize=fuzzer-no-link)
endif()
