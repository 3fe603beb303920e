# Cooker stages, in dependency order. Each stage folder owns its CMakeLists.txt.
foreach(dir parallel import plan atlas unwrap texels capture radiosity shadow probes skin encode seams envmap pack report bake distribute cli)
  add_subdirectory(${dir})
endforeach()
