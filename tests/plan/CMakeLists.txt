glim_add_test(test_plan test_plan.cpp test_lights.cpp)
target_link_libraries(test_plan PRIVATE glim_plan glim_bake glim_import glim_pack glim_format glim_level_writer glim_sweep_report LibXml2::LibXml2 PkgConfig::OIIO)
if(TARGET glimcook)
  add_dependencies(test_plan glimcook)  # the CLI tests run it
endif()
