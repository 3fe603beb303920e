# Fuzzing the .glim reader. With -DGLIM_FUZZ=ON (clang): a libFuzzer binary.
# Otherwise the same entry point runs under a replay driver as a ctest.
glim_add_library(glim_format_fuzz_seeds seed_inputs.cpp)
target_link_libraries(glim_format_fuzz_seeds PUBLIC glim_format_testkit glim_level_writer)

glim_add_executable(glim_format_corpus make_corpus.cpp)
target_link_libraries(glim_format_corpus PRIVATE glim_format_fuzz_seeds)

if(GLIM_FUZZ)
  glim_add_executable(fuzz_format fuzz_read_level.cpp)
  target_compile_options(fuzz_format PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_format PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_format PRIVATE glim_format glim_level_writer glim_format_testkit)
else()
  glim_add_executable(test_format_fuzz_replay fuzz_read_level.cpp replay_main.cpp)
  target_link_libraries(test_format_fuzz_replay PRIVATE glim_format glim_level_writer glim_format_fuzz_seeds)
  add_test(NAME format_fuzz_replay COMMAND test_format_fuzz_replay 4000 12345)
  glim_label_test(format_fuzz_replay fuzz)
endif()
