# The sample level generator: geometry unit tests, and end-to-end tests that
# run build/bin/glim-make-sample and load what it wrote with tinygltf.
glim_add_test(test_samples_mesh_builders mesh_builders_test.cpp)
target_link_libraries(test_samples_mesh_builders PRIVATE glim_make_sample)

glim_add_test(test_samples_courtyard
  generated_sample.cpp
  uv_raster.cpp
  courtyard_content_test.cpp
  lightmap_uv_test.cpp
  draco_variant_test.cpp
  cli_test.cpp
  LABELS bake)
target_link_libraries(test_samples_courtyard PRIVATE glim_make_sample glim_tinygltf glim_glm)
add_dependencies(test_samples_courtyard glim-make-sample)

# Importing both files needs the importer (and the cooker's skin curvature).
glim_add_test(test_samples_import generated_sample.cpp import_test.cpp LABELS bake)
target_link_libraries(test_samples_import PRIVATE glim_make_sample glim_import glim_skin glim_tinygltf glim_glm)
add_dependencies(test_samples_import glim-make-sample)
