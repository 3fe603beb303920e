# Benchmarks: separate executables, never run by ctest (docs/performance.md has their tables).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_capture bench_capture.cpp)
  target_link_libraries(bench_capture PRIVATE glim_capture glim_import embree benchmark::benchmark)
  target_compile_definitions(bench_capture PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
endif()
