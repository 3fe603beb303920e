glim_add_test(test_distribute_protocol protocol_test.cpp LABELS bake)
target_link_libraries(test_distribute_protocol PRIVATE glim_distribute glim_bake glim_pack)

# The sample level through glimcook: --shards 1 and 3 against the plain bake, a shard killed
# mid-pass, a driver killed and resumed, a re-bake (exits and bytes of the real binary).
glim_add_executable(test_distribute_cli shard_cli_test.cpp)
target_link_libraries(test_distribute_cli PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_distribute_cli PRIVATE GLIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
gtest_discover_tests(test_distribute_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS bake TIMEOUT 900)

# A real one-node Slurm cluster on localhost running scripts/slurm/bake.sbatch.
add_test(NAME distribute_slurm_local_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_local_cluster.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(distribute_slurm_local_cluster PROPERTIES LABELS bake TIMEOUT 1200)
