# Format tests: round trips, quantisation bounds, corrupted input, atomic writes, packScene.
glim_add_library(glim_format_testkit sample_levels.cpp file_patch.cpp)
target_link_libraries(glim_format_testkit PUBLIC glim_format)

foreach(t roundtrip quantise corrupt write pack)
  glim_add_test(test_format_${t} ${t}_test.cpp)
  target_link_libraries(test_format_${t} PRIVATE glim_format_testkit glim_pack)
endforeach()

if(GLIM_BENCHMARKS)
  glim_add_executable(bench_format_read read_benchmark.cpp)
  target_link_libraries(bench_format_read PRIVATE glim_format_testkit glim_level_writer benchmark::benchmark)
endif()
