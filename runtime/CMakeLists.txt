# Runtime parts, in dependency order. Nothing here links cooker/.
foreach(dir math format quality gfx render)
  add_subdirectory(${dir})
endforeach()
