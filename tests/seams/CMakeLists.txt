glim_add_test(test_seams seam_stitch_test.cpp LABELS bake)
target_link_libraries(test_seams PRIVATE glim_seams glim_bake glim_unwrap glim_pack glim_format)
