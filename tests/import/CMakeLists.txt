glim_add_test(import_tests
  khronos_assets_test.cpp
  draco_pairs_test.cpp
  bad_input_test.cpp
  extras_test.cpp
  scene_graph_test.cpp
  geometry_test.cpp)
target_link_libraries(import_tests PRIVATE glim_import glim_glm nlohmann_json::nlohmann_json PkgConfig::OIIO)
if(TARGET glimcook)
  add_dependencies(import_tests glimcook)  # the CLI tests run it
endif()

# Must show: glimcook inspect --json gives the same triangle count for the three Duck variants.
foreach(variant glTF/Duck.gltf glTF-Draco/Duck.gltf glTF-Binary/Duck.glb)
  set(duck ${GLIM_SHARED_DIR}/assets/khronos/Duck/${variant})
  if(TARGET glimcook AND EXISTS ${duck})
    string(REPLACE "/" "_" tag ${variant})
    add_test(NAME inspect_duck_${tag} COMMAND glimcook inspect ${duck} --json)
    set_tests_properties(inspect_duck_${tag} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "\"triangles\": 4212,")
  endif()
endforeach()
