# Benchmarks are programs, not timed tests: `build/bench/kolsky_bench --help`.
add_executable(kolsky_bench bench_platen.cpp)
target_link_libraries(kolsky_bench PRIVATE kolsky_loadings CLI11::CLI11)
