glim_add_test(seam_stitch_test seam_stitch_test.cpp)
target_link_libraries(seam_stitch_test PRIVATE glim_seams glim_bake glim_unwrap glim_pack glim_format)
target_include_directories(seam_stitch_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../radiosity)
