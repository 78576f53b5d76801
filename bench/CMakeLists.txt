# Google Benchmark suites (never run by ctest; see docs/benchmarks.md for how and where).
find_package(benchmark REQUIRED)
add_executable(dem_benchmark dem_benchmark.cpp)
target_link_libraries(dem_benchmark PRIVATE viper::simulators benchmark::benchmark)
viper_set_warnings(dem_benchmark)
