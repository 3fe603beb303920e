# The cooked level format: structs, reader + validator. The writer is in cooker/pack.
glim_add_library(glim_format level.cpp crc32.cpp section_view.cpp read_level.cpp decode_sections.cpp)
target_link_libraries(glim_format PUBLIC glim_math)

# Fuzz builds instrument the reader for coverage (the fuzz target links libFuzzer itself).
if(GLIM_FUZZ)
  target_compile_options(glim_format PRIVATE -fsanitize=fuzzer-no-link)
endif()
