glim_add_executable(glim-info main.cpp)
target_link_libraries(glim-info PRIVATE glim_platform nlohmann_json::nlohmann_json)
