find_package(OpenSSL 3 REQUIRED)

# Pure core: the PoA chain (no DDS, no clock, no threads, no files; OpenSSL for crypto only).
set(SWARM_CHAIN_PRIMITIVES  # encoding, hashing, keys, transactions, blocks, genesis
    chain/encoding.cpp
    chain/hash.cpp
    chain/keys.cpp
    chain/transaction.cpp
    chain/block.cpp
    chain/genesis.cpp
)
set(SWARM_CHAIN_CONTRACT    # chain state: nonces and the GLBS contract
    chain/contract.cpp
    chain/chain_state.cpp
)
set(SWARM_CHAIN_CONSENSUS   # Clique rules and sealing, block tree and fork choice, tx pool
    chain/clique.cpp
    chain/block_tree.cpp
    chain/tx_pool.cpp
)
add_library(swarm_chain STATIC ${SWARM_CHAIN_PRIMITIVES} ${SWARM_CHAIN_CONTRACT} ${SWARM_CHAIN_CONSENSUS})
add_library(swarm::chain ALIAS swarm_chain)
target_include_directories(swarm_chain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_chain PUBLIC swarm::common OpenSSL::Crypto PRIVATE swarm_warnings)

# Pure core: the behaviour FSM.
add_library(swarm_controller STATIC
    controller/random_walk.cpp
    controller/controller.cpp
)
add_library(swarm::controller ALIAS swarm_controller)
target_link_libraries(swarm_controller PUBLIC swarm::scenario PRIVATE swarm_warnings)

add_library(swarm_node_dds STATIC
    dds/node_adapter.cpp
)
add_library(swarm::node_dds ALIAS swarm_node_dds)
target_link_libraries(swarm_node_dds PUBLIC swarm::controller swarm::dds PRIVATE swarm_warnings)

add_executable(swarm-node main.cpp)
target_link_libraries(swarm-node PRIVATE swarm::node_dds swarm::config swarm_warnings)

# Edge: the chain's files (PEM key files, genesis.yaml). File I/O and yaml-cpp live here, not in
# swarm::chain.
add_library(swarm_chain_files STATIC
    chain_files/key_file.cpp
    chain_files/genesis_file.cpp
)
add_library(swarm::chain_files ALIAS swarm_chain_files)
target_link_libraries(swarm_chain_files PUBLIC swarm::chain PRIVATE swarm::config yaml-cpp swarm_warnings)

# swarm-keygen --config FILE [--set key=value ...] --out DIR: the run's keys and genesis.
add_executable(swarm-keygen keygen_main.cpp)
target_link_libraries(swarm-keygen PRIVATE swarm::chain_files swarm::config swarm_warnings)
