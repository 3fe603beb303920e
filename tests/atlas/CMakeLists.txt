glim_add_test(test_atlas atlas_test.cpp)
target_link_libraries(test_atlas PRIVATE glim_atlas)
