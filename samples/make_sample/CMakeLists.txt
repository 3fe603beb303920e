# glim-make-sample: generates the bundled sample levels (glTF 2.0, plain and
# Draco-compressed) at build or demo time; nothing binary is committed.
glim_add_library(glim_make_sample
  chart_layout.cpp
  box_mesh.cpp
  sphere_mesh.cpp
  courtyard.cpp
  draco_primitive.cpp
  gltf_model.cpp
  gltf_writer.cpp
  make_sample.cpp)
target_link_libraries(glim_make_sample PUBLIC glim_tinygltf glim_glm)

glim_add_executable(glim-make-sample main.cpp)
target_link_libraries(glim-make-sample PRIVATE glim_make_sample)
