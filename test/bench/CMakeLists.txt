# Benchmarks print figures; they are never tests (timings are not asserted).
add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE swarm::world_core swarm_warnings)
target_compile_options(bench_world PRIVATE -O2)

# Ed25519 sign/verify rates and context-free block checks; chain_bench.sh adds `openssl speed`.
add_executable(bench_chain chain_bench.cpp)
target_link_libraries(bench_chain PRIVATE swarm::chain swarm_warnings)
target_compile_options(bench_chain PRIVATE -O2)

# Full block validation throughput and memory per 1,000 blocks held by the block tree.
add_executable(bench_block_tree block_tree_bench.cpp)
target_link_libraries(bench_block_tree PRIVATE swarm::chain swarm_warnings)
target_compile_options(bench_block_tree PRIVATE -O2)
