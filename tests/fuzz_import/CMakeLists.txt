# The importer's fuzz entry point. With -DGLIM_FUZZ=ON (clang): a libFuzzer
# binary. Always: a replay driver run by ctest over the seeds and seeded
# random mutations of them.
if(GLIM_FUZZ)
  glim_add_executable(fuzz_import fuzz_import.cpp)
  target_link_libraries(fuzz_import PRIVATE glim_import)
  target_compile_options(fuzz_import PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_import PRIVATE -fsanitize=fuzzer)
endif()

glim_add_executable(fuzz_import_replay fuzz_import.cpp replay_main.cpp)
target_link_libraries(fuzz_import_replay PRIVATE glim_import)
set(replay_inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
foreach(asset khronos/Box/glTF-Binary/Box.glb khronos/BoxTextured/glTF-Binary/BoxTextured.glb)
  if(EXISTS ${GLIM_SHARED_DIR}/assets/${asset})
    list(APPEND replay_inputs ${GLIM_SHARED_DIR}/assets/${asset})
  endif()
endforeach()
add_test(NAME fuzz_import_replay COMMAND fuzz_import_replay ${replay_inputs} --mutations=400)
set_tests_properties(fuzz_import_replay PROPERTIES TIMEOUT 300)
glim_label_test(fuzz_import_replay fuzz)
