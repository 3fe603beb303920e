# Irradiance volume: codec round trip, run-time sampling rules, placement and bake.
glim_add_test(test_probes_codec probe_codec_test.cpp)
target_link_libraries(test_probes_codec PRIVATE glim_math glim_glm)

glim_add_test(test_probes_sampling probe_sampling_test.cpp)
target_link_libraries(test_probes_sampling PRIVATE glim_probes glim_math glim_glm)

glim_add_test(test_probes_bake probe_bake_test.cpp)
target_link_libraries(test_probes_bake PRIVATE glim_probes glim_radiosity glim_atlas glim_texels glim_capture)
