glim_add_test(test_texels test_texels.cpp)
target_link_libraries(test_texels PRIVATE glim_texels)
