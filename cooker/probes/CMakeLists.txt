# Irradiance volume: probe placement, capture with the final lighting, validity,
# static sun visibility, encoding into format::ProbeGrid, probes.csv. docs/probes.md.
glim_add_library(glim_probes probe_grid.cpp bake_probes.cpp encode_probes.cpp probes_csv.cpp)
target_link_libraries(glim_probes PUBLIC glim_capture glim_radiosity glim_format glim_math glim_glm)

