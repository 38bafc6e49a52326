find_package(benchmark REQUIRED)
add_executable(drape_bench solver_bench.cpp)
target_link_libraries(drape_bench PRIVATE drape benchmark::benchmark drape_warnings)
