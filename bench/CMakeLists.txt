find_package(benchmark REQUIRED)
# One program: N x N cloths (solver_bench.cpp) and, with the scene loader, the seed scenes.
add_executable(drape_bench solver_bench.cpp $<$<BOOL:${DRAPE_BUILD_APPS}>:scene_bench.cpp>)
target_link_libraries(drape_bench PRIVATE drape benchmark::benchmark drape_warnings)
if(DRAPE_BUILD_APPS)
  target_link_libraries(drape_bench PRIVATE drape_scene)
endif()
target_compile_definitions(drape_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
