# Irradiance volume: codec round trip, run-time sampling rules, placement and bake.
glim_add_test(test_probes_codec test_probe_codec.cpp)
target_link_libraries(test_probes_codec PRIVATE glim_math glim_glm)

glim_add_test(test_probes_sampling test_probe_sampling.cpp)
target_link_libraries(test_probes_sampling PRIVATE glim_probes glim_math glim_glm)

glim_add_test(test_probes_bake test_probe_bake.cpp)
target_link_libraries(test_probes_bake PRIVATE glim_probes glim_radiosity glim_atlas glim_texels glim_capture)

# Cost of one run-time lookup (the renderer does one per dynamic object per frame); not run by ctest.
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_probes_sampling bench_probe_sampling.cpp)
  target_link_libraries(bench_probes_sampling PRIVATE glim_math glim_glm benchmark::benchmark)
endif()

# The probe stage timed on a real level (import, lightmap for the final lighting, probes).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_probes_bake bench_probe_bake.cpp)
  target_link_libraries(bench_probes_bake PRIVATE glim_probes glim_import glim_radiosity glim_atlas glim_texels glim_capture)
endif()
