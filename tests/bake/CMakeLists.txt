glim_add_test(test_bake bake_test.cpp LABELS bake)
target_link_libraries(test_bake PRIVATE glim_bake glim_import glim_pack glim_format PkgConfig::OIIO)
