# The runtime's skin permutation: the GLSL approximations (shaders_gles2/skin_fit.glsl,
# rendered headless on both APIs) against the C++ ones (cooker/skin), hard inputs,
# the sampler budgets of the skin and skin-LUT permutations, and the renderer
# dropping the LUT where the tier's shadow takes its sampler. Skipped where no
# GL context can be made.
glim_add_test(test_skin_render skin_glsl_test.cpp skin_budget_test.cpp skin_trim_test.cpp LABELS gl)
target_link_libraries(test_skin_render PRIVATE glim_skin glim_gfx glim_render glim_pack glim_platform_test_support)

# The sample end to end on both APIs (it checks that each panel was drawn by the
# permutation it is labelled with); exit 77 = no GL context, reported as skipped.
foreach(api gles2 gl3)
  add_test(NAME glim_skin_sample_${api}
           COMMAND glim-skin -o ${CMAKE_CURRENT_BINARY_DIR}/glim_skin_${api} --api ${api} --size 96)
  set_tests_properties(glim_skin_sample_${api} PROPERTIES SKIP_RETURN_CODE 77)
  glim_label_test(glim_skin_sample_${api} gl)
endforeach()
