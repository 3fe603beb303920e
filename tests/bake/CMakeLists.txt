glim_add_test(test_bake test_bake.cpp)
target_link_libraries(test_bake PRIVATE glim_bake glim_import glim_pack glim_format PkgConfig::OIIO)
