# Benchmarks: separate executables, never run by ctest (docs/performance.md has their tables).
if(GLIM_BENCHMARKS)
  glim_add_executable(bench_capture bench_capture.cpp)
  target_link_libraries(bench_capture PRIVATE glim_capture glim_import embree benchmark::benchmark)
  target_compile_definitions(bench_capture PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
endif()

# Sky occlusion of lightmapper.h's gazebo: time and error per sampler (docs/performance.md).
glim_add_executable(bench_gazebo bench_gazebo.cpp)
target_link_libraries(bench_gazebo PRIVATE glim_radiosity glim_texels glim_atlas glim_capture glim_import)
target_compile_definitions(bench_gazebo PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")

# Convergence of the bounces in a closed white room: plain series against tail + fewer later rays.
glim_add_executable(bench_bright_room bench_bright_room.cpp)
target_link_libraries(bench_bright_room PRIVATE glim_radiosity glim_texels glim_atlas glim_capture glim_import)
target_include_directories(bench_bright_room PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../radiosity)

# Automatic lightmap UVs: time, charts, stretch and occupancy on FlightHelmet and a 1M-triangle terrain.
glim_add_executable(bench_unwrap bench_unwrap.cpp)
target_link_libraries(bench_unwrap PRIVATE glim_plan glim_unwrap glim_atlas glim_texels glim_import)
target_include_directories(bench_unwrap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unwrap)
target_compile_definitions(bench_unwrap PRIVATE GLIM_SHARED_DIR="${GLIM_SHARED_DIR}")
