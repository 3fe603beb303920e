# Benchmarks: separate executables, never run by ctest (docs/performance.md has their tables).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_capture bench_capture.cpp)
  target_link_libraries(bench_capture PRIVATE glim_capture glim_import embree benchmark::benchmark)
  target_compile_definitions(bench_capture PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
endif()

# The GL raster capture (llvmpipe here) next to Embree on bench_capture's points (docs/performance.md
# "GL raster capture"). Prints a table; asserts no time.
glim_add_executable(bench_gl_capture bench_gl_capture.cpp)
target_link_libraries(bench_gl_capture PRIVATE glim_gl_capture glim_capture glim_import)
target_compile_definitions(bench_gl_capture PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
add_test(NAME bench_gl_capture_runs COMMAND bench_gl_capture --reps 1 --res 4 --points 20)
glim_label_test(bench_gl_capture_runs bench gl)

# Sky occlusion of lightmapper.h's gazebo: time and error per sampler (docs/performance.md).
glim_add_executable(bench_gazebo bench_gazebo.cpp)
target_link_libraries(bench_gazebo PRIVATE glim_radiosity glim_texels glim_atlas glim_capture glim_gl_capture glim_import)
target_compile_definitions(bench_gazebo PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")

# Convergence of the bounces in a closed white room: plain series against tail + fewer later rays.
glim_add_executable(bench_bright_room bench_bright_room.cpp)
target_link_libraries(bench_bright_room PRIVATE glim_radiosity glim_texels glim_atlas glim_capture glim_import)

# Automatic lightmap UVs: time, charts, stretch and occupancy on FlightHelmet and a 1M-triangle terrain.
glim_add_executable(bench_unwrap bench_unwrap.cpp)
target_link_libraries(bench_unwrap PRIVATE glim_plan glim_unwrap glim_atlas glim_texels glim_import)
target_include_directories(bench_unwrap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unwrap)
target_compile_definitions(bench_unwrap PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")

# The distributed bake: wall time of the 4x4 gazebo with 1, 2, 4 local shards, protocol overhead
# and a projection to more nodes (docs/distributed.md). Runs build/bin/glimcook.
glim_add_executable(bench_distribute bench_distribute.cpp)
target_link_libraries(bench_distribute PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(bench_distribute PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}" GLIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# The seam stitch on FlightHelmet: decoded seam gap as baked, float-stitched and code-stitched, and time.
glim_add_executable(bench_seams bench_seams.cpp)
target_link_libraries(bench_seams PRIVATE glim_bake glim_seams glim_plan glim_import)
target_compile_definitions(bench_seams PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")

# Frame time of the runtime renderer: API x shadow tier (x device profile), and the ESM shadow map
# size (docs/frame-times.md). --cook DIR runs glim-make-sample and glimcook from the same bin folder.
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_frame bench_frame.cpp)
  target_link_libraries(bench_frame PRIVATE glim_render glim_format)
endif()

# The static-shadow bake: distance-field and shadow-map stages on tests/support/shadow_scenes.h's
# plate (docs/static-shadow.md).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_shadow bench_shadow.cpp)
  target_link_libraries(bench_shadow PRIVATE glim_shadow glim_atlas glim_texels glim_capture glim_import)
endif()

# Reading and validating .glim files (docs/format.md).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_format_read bench_format_read.cpp)
  target_link_libraries(bench_format_read PRIVATE glim_format_testkit glim_level_writer benchmark::benchmark)
endif()

# Cost of one run-time probe lookup (the renderer does one per dynamic object per frame), and the
# probe stage timed on a real level (import, lightmap for the final lighting, probes).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_probes_sampling bench_probes_sampling.cpp)
  target_link_libraries(bench_probes_sampling PRIVATE glim_math glim_glm benchmark::benchmark)
  glim_add_executable(bench_probes_bake bench_probes_bake.cpp)
  target_link_libraries(bench_probes_bake PRIVATE glim_probes glim_import glim_radiosity glim_atlas glim_texels
                        glim_capture)
endif()

# Smoke runs (label bench): each Google Benchmark executable runs every case once, briefly, so that a
# benchmark that no longer runs is noticed; no time is asserted.
if(GLIM_BENCHMARKS)
  foreach(b bench_capture bench_format_read bench_probes_sampling)
    add_test(NAME ${b}_runs COMMAND ${b} --benchmark_min_time=0.001)
    glim_label_test(${b}_runs bench)
  endforeach()
endif()

# Bake cost against scene size: the gazebo on an N x N grid, instanced and flattened (docs/performance.md "Scaling").
glim_add_executable(bench_scale bench_scale.cpp)
target_link_libraries(bench_scale PRIVATE glim_bake glim_plan glim_import)
target_compile_definitions(bench_scale PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
