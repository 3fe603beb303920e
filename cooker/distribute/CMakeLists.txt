# Distributed bake: the bake as steps over a shared work directory (docs/distributed.md).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # libxxhash-dev: content keys
glim_add_library(glim_distribute work_file.cpp content_hash.cpp step_session.cpp work_dir.cpp local_workers.cpp)
target_link_libraries(glim_distribute PUBLIC glim_bake glim_plan glim_pack glim_format PRIVATE PkgConfig::XXHASH)
