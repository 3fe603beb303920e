# The cooker's one parallel loop (fixed chunks, ordered merge, progress, exceptions, per-worker
# scratch); every stage that uses more than one core links it. Guarantees: parallel_for.h.
glim_add_library(glim_parallel parallel_for.cpp)
target_link_libraries(glim_parallel PUBLIC Threads::Threads)
