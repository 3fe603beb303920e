# Radiance capture: cube-map layout + SH projection; backends (Embree rays, later GL raster).
glim_add_library(glim_capture cube_sh.cpp embree_capture.cpp)
target_link_libraries(glim_capture PUBLIC glim_glm PRIVATE embree Threads::Threads)
