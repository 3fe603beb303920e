glim_add_test(test_shadow shadow_edge_test.cpp shadow_cases_test.cpp static_shadow_math_test.cpp
              LABELS bake FILTER -StaticShadowMath.*)
glim_test_group(test_shadow FILTER StaticShadowMath.* LABELS unit)
target_link_libraries(test_shadow PRIVATE glim_shadow glim_atlas glim_texels glim_capture)
