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

# Pure core: one robot's chain node as a state machine (inbox in, outbox out): the peer layer and
# its protocols (chain sync, attestation, countdown), each with its messages.
add_library(swarm_sync STATIC
    sync/known_set.cpp
    sync/chain_sync_messages.cpp
    sync/attestation_messages.cpp
    sync/countdown_messages.cpp
    sync/messages.cpp
    sync/peer_layer.cpp
    sync/chain_sync.cpp
    sync/attestation.cpp
    sync/countdown.cpp
    sync/sync_node.cpp
    sync/step_report.cpp
)
add_library(swarm::sync ALIAS swarm_sync)
target_link_libraries(swarm_sync PUBLIC swarm::chain PRIVATE swarm_warnings)

# Pure core: the network between two linked robots (delivery rule and comm model), one per receiver.
add_library(swarm_net STATIC net/delivery.cpp)
add_library(swarm::net ALIAS swarm_net)
target_link_libraries(swarm_net PUBLIC swarm::sync swarm::scenario PRIVATE swarm_warnings)

# Pure core: the behaviour FSM.
add_library(swarm_controller STATIC
    controller/avoidance.cpp
    controller/random_walk.cpp
    controller/navigator.cpp
    controller/controller.cpp
)
add_library(swarm::controller ALIAS swarm_controller)
target_link_libraries(swarm_controller PUBLIC swarm::scenario PRIVATE swarm_warnings)

# Pure core: when an extinguisher shoots (the paper's trigger, chain-paced, local agreement).
add_library(swarm_trigger STATIC trigger/chain_lag.cpp trigger/ready_hold.cpp trigger/trigger.cpp)
add_library(swarm::trigger ALIAS swarm_trigger)
target_link_libraries(swarm_trigger PUBLIC swarm::sync PRIVATE swarm_warnings)

# Pure core: one robot's mind (controller + chain node), its event log lines, and a run's chain
# identity (keys and genesis) from the config.
# The event log's field names and typed records (header-only, common/record.hpp): the node writes
# them, the metrics read them.
add_library(swarm_event_fields INTERFACE)
add_library(swarm::event_fields ALIAS swarm_event_fields)
target_include_directories(swarm_event_fields INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_event_fields INTERFACE swarm::json)

add_library(swarm_robot STATIC
    robot/robot_node.cpp
    robot/event_log.cpp
    robot/run_chain.cpp
)
add_library(swarm::robot ALIAS swarm_robot)
target_link_libraries(swarm_robot PUBLIC swarm::controller swarm::sync swarm::net swarm::trigger
                      PRIVATE swarm::json swarm::event_fields swarm_warnings)

# Pure core: a Byzantine robot's faulty minds, which act on an honest robot where it is built (run/).
add_library(swarm_byzantine STATIC byzantine/adversary.cpp)
add_library(swarm::byzantine ALIAS swarm_byzantine)
target_link_libraries(swarm_byzantine PUBLIC swarm::robot PRIVATE swarm::event_fields swarm_warnings)

# Pure core of the node's DDS edge: the lockstep barrier (transport completeness, before delivery).
add_library(swarm_lockstep STATIC dds/lockstep_barrier.cpp)
add_library(swarm::lockstep ALIAS swarm_lockstep)
target_link_libraries(swarm_lockstep PUBLIC swarm::sync PRIVATE swarm_warnings)

# A robot's side of a tick, in one order for both transports: the step, its event lines and its
# block store (no DDS, no threads).
add_library(swarm_robot_drive STATIC drive/robot_driver.cpp)
add_library(swarm::robot_drive ALIAS swarm_robot_drive)
target_link_libraries(swarm_robot_drive PUBLIC swarm::robot swarm::chain_files PRIVATE swarm_warnings)

add_library(swarm_node_dds STATIC
    dds/node_adapter.cpp
    dds/chain_convert.cpp
    dds/adapter_lines.cpp
)
add_library(swarm::node_dds ALIAS swarm_node_dds)
target_link_libraries(swarm_node_dds PUBLIC swarm::robot swarm::lockstep swarm::dds
                      PRIVATE swarm::robot_drive swarm::json swarm::event_fields swarm_warnings)

# Edge: the chain's files (PEM key files, genesis.yaml, the block store). File I/O and yaml-cpp
# live here, not in swarm::chain.
add_library(swarm_chain_files STATIC
    chain_files/key_file.cpp
    chain_files/genesis_file.cpp
    chain_files/block_store.cpp
)
add_library(swarm::chain_files ALIAS swarm_chain_files)
target_link_libraries(swarm_chain_files PUBLIC swarm::chain PRIVATE swarm::yaml_read yaml-cpp
                      swarm_warnings)
