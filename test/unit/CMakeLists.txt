# One gtest binary per library, discovered with a per-library prefix. `unit_tests` builds them
# all and nothing else (launch/test-sanitized.sh builds only that).
add_custom_target(unit_tests)
function(swarm_unit_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main swarm_warnings)
    gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
    add_dependencies(unit_tests ${name})
endfunction()

swarm_unit_test(unit_json
    SOURCES json/json_test.cpp
    LIBS swarm::json)

swarm_unit_test(unit_config
    SOURCES config/loader_test.cpp config/fields_test.cpp config/command_line_test.cpp
    LIBS swarm::config yaml-cpp)
target_compile_definitions(unit_config PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

swarm_unit_test(unit_world_core
    SOURCES
        world/collision_test.cpp
        world/kinematics_test.cpp
        world/link_mask_test.cpp
        world/sensors_test.cpp
        world/world_test.cpp
        world/link_script_test.cpp
        world/fire_test.cpp
        world/placement_test.cpp
        world/world_files_test.cpp
        world/fire_log_test.cpp
        world/world_driver_test.cpp
    LIBS swarm::world_core swarm::world_io swarm::world_drive)

swarm_unit_test(unit_controller
    SOURCES controller/random_walk_test.cpp controller/navigator_test.cpp controller/fire_fsm_test.cpp
        controller/find_patch_test.cpp controller/chain_view_test.cpp
    LIBS swarm::controller)

swarm_unit_test(unit_msgs
    SOURCES msgs/convert_test.cpp msgs/topic_qos_test.cpp msgs/process_test.cpp msgs/addressee_filter_test.cpp
        msgs/type_registration_test.cpp msgs/sample_json_test.cpp msgs/keyed_type_test.cpp msgs/chain_bundle_test.cpp
    LIBS swarm::dds)

swarm_unit_test(unit_chain
    SOURCES
        chain/encoding_test.cpp
        chain/keys_test.cpp
        chain/transaction_test.cpp
        chain/block_test.cpp
        chain/genesis_test.cpp
    LIBS swarm::chain)

swarm_unit_test(unit_contract
    SOURCES
        contract/contract_test.cpp
        contract/chain_state_test.cpp
        contract/auto_delay_test.cpp
    LIBS swarm::chain)

swarm_unit_test(unit_consensus
    SOURCES consensus/clique_test.cpp consensus/block_tree_test.cpp consensus/tx_pool_test.cpp
            consensus/network_test.cpp
    LIBS swarm::chain)

swarm_unit_test(unit_chain_files
    SOURCES chain_files/chain_files_test.cpp chain_files/block_store_test.cpp
    LIBS swarm::chain_files)

swarm_unit_test(unit_sync
    SOURCES sync/sync_node_test.cpp sync/lossy_network_test.cpp sync/peer_layer_test.cpp
    LIBS swarm::sync swarm::net)

swarm_unit_test(unit_net
    SOURCES net/delivery_test.cpp
    LIBS swarm::net)

swarm_unit_test(unit_world_dds
    SOURCES world_dds/world_summary_test.cpp
    LIBS swarm::world_dds)

swarm_unit_test(unit_robot
    SOURCES robot/robot_node_test.cpp robot/event_log_test.cpp robot/run_chain_test.cpp robot/local_clock_test.cpp
    LIBS swarm::robot)

swarm_unit_test(unit_trigger
    SOURCES trigger/trigger_test.cpp trigger/ready_hold_test.cpp trigger/chain_lag_test.cpp
    LIBS swarm::trigger)

swarm_unit_test(unit_node_dds
    SOURCES node_dds/chain_convert_test.cpp node_dds/adapter_lines_test.cpp
    LIBS swarm::node_dds swarm::event_fields)

# Links the barrier alone: it needs no DDS.
swarm_unit_test(unit_lockstep
    SOURCES lockstep/lockstep_barrier_test.cpp
    LIBS swarm::lockstep)

swarm_unit_test(unit_metrics
    SOURCES metrics/metrics_test.cpp metrics/run_logs_test.cpp metrics/run_dir_test.cpp metrics/event_line_test.cpp
    LIBS swarm::metrics swarm::metrics_io swarm::robot swarm::chain_files swarm::config)
# The run-directory tests also run the tool on them.
add_dependencies(unit_metrics swarm-metrics)
target_compile_definitions(unit_metrics PRIVATE SWARM_METRICS_BIN="$<TARGET_FILE:swarm-metrics>")

# The in-process runner and the run layer; the fire scenario tests run whole swarms in-process.
swarm_unit_test(unit_run
    SOURCES run/in_process_swarm_test.cpp run/sim_run_test.cpp run/heads_test.cpp run/fire_scenario_test.cpp
        run/auto_delay_test.cpp run/byzantine_test.cpp run/drift_test.cpp run/ready_state_test.cpp run/identity_test.cpp run/records_test.cpp
    LIBS swarm::sim_run swarm::metrics_io swarm::identity swarm::config)
target_compile_definitions(unit_run PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# swarm-monitor's pure parts: the recording formats (MCAP files made with the MCAP library itself
# too), bag-info and the chain table.
swarm_unit_test(unit_monitor
    SOURCES run/monitor_test.cpp run/mcap_recording_test.cpp run/monitor_verbs_test.cpp run/foxglove_test.cpp
    LIBS swarm::monitor swarm_mcap)

swarm_unit_test(unit_progress
    SOURCES run/progress_test.cpp
    LIBS swarm::progress)
