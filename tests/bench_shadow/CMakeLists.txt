# Static-shadow bake benchmark: a plain timer program printing a table (docs/static-shadow.md); not run by ctest.
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_shadow bench_shadow.cpp)
  target_link_libraries(bench_shadow PRIVATE glim_shadow glim_atlas glim_texels glim_capture glim_import)
endif()
