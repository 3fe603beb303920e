# tinygltf (header-only in use) with Draco; shared by the importer and the sample generator.
add_library(glim_tinygltf STATIC tinygltf_impl.cpp)
target_include_directories(glim_tinygltf SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(glim_tinygltf PUBLIC draco::draco nlohmann_json::nlohmann_json)
target_compile_options(glim_tinygltf PRIVATE -w)

# glim_import (the importer) is defined below by the foundation work.
