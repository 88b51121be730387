# Benchmarks print figures; they are never tests (timings are not asserted).
add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE swarm::world_core swarm_warnings)
target_compile_options(bench_world PRIVATE -O2)
