# Radiance capture: cube-map layout + SH projection; backends (Embree rays, later GL raster).
glim_add_library(glim_capture cube_sh.cpp embree_capture.cpp)
target_link_libraries(glim_capture PUBLIC glim_glm PRIVATE embree glim_parallel)
# The capture's inner loops take square roots of values known to be >= 0: no errno, so the
# compiler emits the bare instruction instead of a call-guarded one, and vectorises the
# direction loop (the default -O2 cost model leaves loops with a remainder scalar).
target_compile_options(glim_capture PRIVATE -fno-math-errno -fvect-cost-model=dynamic)

# The GL raster backend (gl_capture.h): its own library, so that the Embree capture's users do not
# link GL. Uses platform/'s headless contexts and runtime/gfx's programs, textures and targets.
glim_add_library(glim_gl_capture gl_capture.cpp gl_radiance_capture.cpp)
target_link_libraries(glim_gl_capture PUBLIC glim_capture glim_glm PRIVATE glim_gfx glim_platform)
