glim_add_test(test_import
  khronos_assets_test.cpp
  draco_pairs_test.cpp
  bad_input_test.cpp
  extras_test.cpp
  scene_graph_test.cpp
  geometry_test.cpp
  FILTER -BadInput.*:KhronosAssets.*:GlimExtras.*)
# These run glimcook as a user does.
glim_test_group(test_import FILTER BadInput.*:KhronosAssets.*:GlimExtras.* LABELS bake)
target_link_libraries(test_import PRIVATE glim_import glim_glm nlohmann_json::nlohmann_json PkgConfig::OIIO)
add_dependencies(test_import glimcook)  # the CLI tests run it

# Must show: glimcook inspect --json gives the same triangle count for the three Duck variants.
foreach(variant glTF/Duck.gltf glTF-Draco/Duck.gltf glTF-Binary/Duck.glb)
  set(duck ${GLIM_SHARED_DIR}/assets/khronos/Duck/${variant})
  if(EXISTS ${duck})
    string(REPLACE "/" "_" tag ${variant})
    add_test(NAME inspect_duck_${tag} COMMAND glimcook inspect ${duck} --json)
    set_tests_properties(inspect_duck_${tag} PROPERTIES PASS_REGULAR_EXPRESSION "\"triangles\": 4212,")
    glim_label_test(inspect_duck_${tag} bake)
  endif()
endforeach()
