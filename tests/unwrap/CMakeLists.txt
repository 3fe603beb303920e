glim_add_test(test_unwrap test_unwrap.cpp)
target_link_libraries(test_unwrap PRIVATE glim_unwrap glim_atlas)

glim_add_test(test_lightmap_policy test_lightmap_policy.cpp)
target_link_libraries(test_lightmap_policy PRIVATE glim_plan glim_unwrap glim_atlas glim_import)

glim_add_test(test_flight_helmet test_flight_helmet.cpp)
target_link_libraries(test_flight_helmet PRIVATE glim_format glim_math)
if(TARGET glimcook AND TARGET glim-view)
  add_dependencies(test_flight_helmet glimcook glim-view)  # it runs them
endif()
