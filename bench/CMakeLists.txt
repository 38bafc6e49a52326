find_package(benchmark REQUIRED)
# One program: N x N cloths (solver_bench.cpp) and, with the scene loader, the seed scenes.
add_executable(drape_bench solver_bench.cpp $<$<BOOL:${DRAPE_BUILD_APPS}>:scene_bench.cpp>)
target_link_libraries(drape_bench PRIVATE drape benchmark::benchmark drape_warnings)
if(DRAPE_BUILD_APPS)
  target_link_libraries(drape_bench PRIVATE drape_scene)
endif()
target_compile_definitions(drape_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Frames of the seed scenes rendered offscreen (1280x720, with and without MSAA).
if(DRAPE_BUILD_APPS)
  add_executable(drape_render_bench render_bench.cpp)
  target_link_libraries(drape_render_bench PRIVATE drape_render drape_scene benchmark::benchmark drape_warnings)
  target_compile_definitions(drape_render_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
