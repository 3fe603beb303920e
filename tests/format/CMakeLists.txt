# Format tests: round trips, quantisation bounds, corrupted input, atomic writes, packScene.
glim_add_library(glim_format_testkit sample_levels.cpp file_patch.cpp)
target_link_libraries(glim_format_testkit PUBLIC glim_format)
