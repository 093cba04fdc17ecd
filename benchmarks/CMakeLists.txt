# The benchmarks (Google Benchmark). Built only with -DLVTRAJ_BUILD_BENCHMARKS=ON, in Release;
# run them with scripts/bench.sh (which also times the compilation of one mission: benchmarks/compile_time.sh).
find_package(benchmark REQUIRED)

# Separate translation units so that the binary builds in parallel and no one file gets heavy.
add_executable(lvtraj_bench bench_rhs.cpp bench_flight.cpp bench_mission.cpp bench_hybrid.cpp bench_gto.cpp bench_deck.cpp)
find_package(Threads REQUIRED)
target_link_libraries(lvtraj_bench PRIVATE Threads::Threads)
target_link_libraries(lvtraj_bench PRIVATE lvtraj::lvtraj benchmark::benchmark benchmark::benchmark_main)
target_include_directories(lvtraj_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Exact derivatives of a flight against central differences (own binary: it instantiates dual flights).
add_executable(lvtraj_bench_sensitivity bench_sensitivity.cpp)
target_link_libraries(lvtraj_bench_sensitivity PRIVATE lvtraj::lvtraj benchmark::benchmark benchmark::benchmark_main)
target_include_directories(lvtraj_bench_sensitivity PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
