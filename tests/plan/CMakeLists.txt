glim_add_test(test_plan plan_test.cpp lights_test.cpp LABELS bake)
target_link_libraries(test_plan PRIVATE glim_plan glim_bake glim_import glim_pack glim_format glim_level_writer glim_sweep_report LibXml2::LibXml2 PkgConfig::OIIO)
add_dependencies(test_plan glimcook)  # the CLI tests run it
