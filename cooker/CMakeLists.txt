# Cooker stages, in dependency order. Each stage folder owns its CMakeLists.txt.
foreach(dir import plan atlas unwrap texels capture radiosity shadow probes skin encode envmap pack report bake distribute cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
