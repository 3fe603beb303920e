# runtime/gfx: every permutation through glslangValidator (both dialects), the
# sampler budgets of the keys, and programs linked on real contexts (skipped
# where no context can be made).
glim_add_test(test_gfx_shaders shader_validate_test.cpp key_budget_test.cpp)
target_link_libraries(test_gfx_shaders PRIVATE glim_gfx)

glim_add_test(test_gfx_programs program_link_test.cpp LABELS gl)
target_link_libraries(test_gfx_programs PRIVATE glim_gfx glim_platform_test_support)
