# GLSL vs C++: lighting.glsl, the ESM storage paths and blur, the depth packing
# and the environment lookup rendered headless on both APIs and compared with
# runtime/math (skipped where no context can be made).
glim_add_test(test_render_math lighting_test.cpp shadow_test.cpp environment_test.cpp LABELS gl)
target_link_libraries(test_render_math PRIVATE glim_gfx glim_quality glim_math glim_platform_test_support)
