glim_add_test(test_atlas test_atlas.cpp)
target_link_libraries(test_atlas PRIVATE glim_atlas)
