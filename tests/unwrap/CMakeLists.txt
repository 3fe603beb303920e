glim_add_test(test_unwrap unwrap_test.cpp)
target_link_libraries(test_unwrap PRIVATE glim_unwrap glim_atlas)

glim_add_test(test_lightmap_policy lightmap_policy_test.cpp)
target_link_libraries(test_lightmap_policy PRIVATE glim_plan glim_unwrap glim_atlas glim_import)

glim_add_test(test_flight_helmet flight_helmet_test.cpp khronos_models_test.cpp LABELS bake)
target_link_libraries(test_flight_helmet PRIVATE glim_format glim_math)
add_dependencies(test_flight_helmet glimcook glim-view)  # it runs them
