# tinygltf (header-only in use) with Draco; shared by the importer and the sample generator.
add_library(glim_tinygltf STATIC tinygltf_impl.cpp)
target_include_directories(glim_tinygltf SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(glim_tinygltf PUBLIC draco::draco nlohmann_json::nlohmann_json)
target_compile_options(glim_tinygltf PRIVATE -w)

# glim_import (the importer) is defined below by the foundation work.

# The importer: glTF 2.0 (+ Draco, lights, emissive strength, texture transform,
# extras.glim) -> cook::Scene. See docs/gltf-conventions.md.
glim_add_library(glim_import
  import_scene.cpp
  gltf_source.cpp
  accessor_reader.cpp
  draco_primitive.cpp
  geometry.cpp
  image_decode.cpp
  materials.cpp
  glim_extras.cpp
  json_value.cpp
  scene_graph.cpp
  sky_image.cpp)
target_link_libraries(glim_import PUBLIC glim_glm PRIVATE glim_tinygltf PkgConfig::OIIO)

# Fuzz builds: coverage instrumentation for the code the fuzzer explores
# (the fuzz target itself adds -fsanitize=fuzzer and the libFuzzer main).
if(GLIM_FUZZ)
  target_compile_options(glim_import PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(glim_tinygltf PRIVATE -fsanitize=fuzzer-no-link)
endif()
