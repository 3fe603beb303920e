# Platform tests: contexts on every provider, real rendering and read-back,
# DeviceCaps and its probes, the GL table, glim-info.
glim_add_library(glim_platform_test_support gl_test_support.cpp)
target_link_libraries(glim_platform_test_support PUBLIC glim_platform)

glim_add_test(test_platform_context context_test.cpp LABELS gl)
target_link_libraries(test_platform_context PRIVATE glim_platform)

glim_add_test(test_platform_render render_test.cpp probe_test.cpp LABELS gl)
target_link_libraries(test_platform_render PRIVATE glim_platform_test_support)

glim_add_test(test_platform_caps device_caps_test.cpp gl_table_test.cpp gl_loader_test.cpp LABELS gl)
target_link_libraries(test_platform_caps PRIVATE glim_platform nlohmann_json::nlohmann_json)

glim_add_test(test_platform_info glim_info_test.cpp LABELS gl)
target_link_libraries(test_platform_info PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_platform_info glim-info)

# glim-info as a plain command, the way the README shows it.
add_test(NAME glim_info_gles2 COMMAND glim-info --api gles2)
add_test(NAME glim_info_gl3_json COMMAND glim-info --api gl3 --json)
set_tests_properties(glim_info_gles2 glim_info_gl3_json PROPERTIES
  LABELS gl PASS_REGULAR_EXPRESSION "renderableDepthTexture")
