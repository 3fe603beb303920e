glim_add_executable(glimcook main.cpp bake_command.cpp plan_command.cpp sweep_command.cpp import_for_bake.cpp inspect_command.cpp pack_command.cpp verify_command.cpp shard_command.cpp)
target_link_libraries(glimcook PRIVATE glim_import glim_format glim_pack glim_plan glim_unwrap glim_bake glim_distribute)
