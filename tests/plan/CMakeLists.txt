glim_add_test(test_plan plan_test.cpp lights_test.cpp LABELS bake)
target_link_libraries(test_plan PRIVATE glim_plan glim_bake glim_import glim_pack glim_format glim_level_writer glim_sweep_report LibXml2::LibXml2 PkgConfig::OIIO)
add_dependencies(test_plan glimcook)  # the CLI tests run it

# The lightmap density from a budget: the same budget for a 2 m room and the sample courtyard,
# the targets' defaults, forced densities, the policy at the chosen density, FlightHelmet's occupancy.
glim_add_test(test_plan_budget lightmap_budget_test.cpp LABELS bake)
target_link_libraries(test_plan_budget PRIVATE glim_plan glim_atlas glim_texels glim_capture glim_radiosity glim_import glim_pack)
add_dependencies(test_plan_budget glim-make-sample)  # it generates the courtyard
