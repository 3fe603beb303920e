glim_add_test(test_radiosity radiosity_test.cpp LABELS bake)
target_link_libraries(test_radiosity PRIVATE glim_radiosity)
glim_add_test(test_radiosity_instancing instancing_test.cpp LABELS bake)
target_link_libraries(test_radiosity_instancing PRIVATE glim_radiosity)
glim_add_test(test_radiosity_metals metals_test.cpp LABELS bake)
target_link_libraries(test_radiosity_metals PRIVATE glim_radiosity embree)
# The radiosity with the GL raster capture (--capture gl): makes GL contexts, runs glimcook.
glim_add_test(test_radiosity_gl gl_radiosity_test.cpp LABELS gl)
target_link_libraries(test_radiosity_gl PRIVATE glim_radiosity glim_gl_capture glim_plan)
