find_package(OpenSSL 3 REQUIRED)

# Pure core: the PoA chain (no DDS, no clock, no threads, no files; OpenSSL for crypto only).
set(SWARM_CHAIN_PRIMITIVES  # encoding, hashing, keys, transactions, blocks, genesis
    chain/encoding.cpp
    chain/hash.cpp
)
set(SWARM_CHAIN_CONTRACT    # chain state: nonces and the GLBS contract
)
add_library(swarm_chain STATIC ${SWARM_CHAIN_PRIMITIVES} ${SWARM_CHAIN_CONTRACT})
add_library(swarm::chain ALIAS swarm_chain)
target_include_directories(swarm_chain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_chain PUBLIC OpenSSL::Crypto PRIVATE swarm_warnings)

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
