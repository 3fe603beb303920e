glim_add_test(test_texels texels_test.cpp)
target_link_libraries(test_texels PRIVATE glim_texels)
