glim_add_test(test_capture cube_sh_test.cpp embree_capture_test.cpp)
target_link_libraries(test_capture PRIVATE glim_capture)
glim_add_test(test_capture_instancing embree_instancing_test.cpp)
target_link_libraries(test_capture_instancing PRIVATE glim_capture)
# The GL raster capture: closed forms, the gazebo against Embree, determinism (makes GL contexts).
glim_add_test(test_capture_gl gl_capture_test.cpp LABELS gl)
target_link_libraries(test_capture_gl PRIVATE glim_gl_capture glim_capture glim_import)
