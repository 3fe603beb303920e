# Seamless charts (docs/bake.md "Seams"): seam edges per mesh (what the plan counts), their
# sample pairs in the atlas, the least-squares stitch (float SH and encoded codes), and the
# decoded discontinuity measure.
glim_add_library(glim_seam_edges seam_edges.cpp)
target_link_libraries(glim_seam_edges PUBLIC glim_glm)
glim_add_library(glim_seams seam_samples.cpp seam_stitch.cpp seam_discontinuity.cpp)
target_link_libraries(glim_seams PUBLIC glim_seam_edges glim_atlas glim_texels glim_radiosity glim_encode glim_format
  glim_math glim_glm PRIVATE Eigen3::Eigen)
