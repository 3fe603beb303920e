# Automatic lightmap UVs: weld, segment into charts, flatten (projection / LSCM), pack, split seams.
glim_add_library(glim_unwrap mesh_topology.cpp segment_charts.cpp parametrise_chart.cpp pack_charts.cpp
  unwrap_mesh.cpp validate_uv1.cpp)
target_link_libraries(glim_unwrap PUBLIC glim_glm PRIVATE glim_atlas glim_parallel Eigen3::Eigen)
