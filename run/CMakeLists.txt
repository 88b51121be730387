# The run layer, above world/ and node/: the programs, which compose their libraries with the
# run directory's files (layout.hpp, header-only), the in-process runner and the metrics.
# Nothing below includes it.

# What makes a process one of a run's: the run's id (per launch), the DDS scope it gives, and
# the config snapshot every process of the run shares.
add_library(swarm_identity STATIC identity.cpp run_config.cpp)
add_library(swarm::identity ALIAS swarm_identity)
target_link_libraries(swarm_identity PUBLIC swarm::config swarm::common PRIVATE swarm_warnings)

# The processes of a DDS run: the world, one node per robot, and the keys, genesis and run id
# before them; and a monitor, which watches a run.
add_executable(swarm-world world_main.cpp)
target_link_libraries(swarm-world PRIVATE swarm::world_dds swarm::identity swarm::config swarm_warnings)

add_executable(swarm-node node_main.cpp)
target_link_libraries(swarm-node PRIVATE swarm::node_dds swarm::robots swarm::chain_files swarm::identity swarm::config
                      swarm_warnings)

# swarm-keygen --config FILE [--set key=value ...] --out DIR: the run's keys, genesis and id.
add_executable(swarm-keygen keygen_main.cpp)
target_link_libraries(swarm-keygen PRIVATE swarm::robot swarm::chain_files swarm::identity swarm::config
                      swarm_warnings)

# swarm-monitor: a passive participant that lists, echoes, measures, tabulates, records and
# replays what a running swarm sends.
# MCAP's C++ library, header-only and vendored (third_party/mcap/README.md says why), without
# compression: no lz4 or zstd to link, and no CPU spent on it while a swarm is recorded.
add_library(swarm_mcap INTERFACE)
target_include_directories(swarm_mcap SYSTEM INTERFACE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
target_compile_definitions(swarm_mcap INTERFACE MCAP_COMPRESSION_NO_LZ4 MCAP_COMPRESSION_NO_ZSTD)
# The WebSocket server of swarm-monitor foxglove: websocketpp 0.8.2 (Debian) over standalone asio,
# whose headers compile only as C++17, so it is a target of its own behind a plain interface.
add_library(swarm_ws STATIC monitor/ws_server.cpp)
set_target_properties(swarm_ws PROPERTIES CXX_STANDARD 17)
target_compile_definitions(swarm_ws PRIVATE ASIO_STANDALONE)
target_include_directories(swarm_ws PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(swarm_ws PRIVATE Threads::Threads swarm_warnings)
add_library(swarm_monitor STATIC monitor/topic_codec.cpp monitor/chain_table.cpp monitor/recording.cpp
                                 monitor/foxglove_protocol.cpp monitor/foxglove_scene.cpp
                                 monitor/mcap_recording.cpp monitor/bag_info.cpp monitor/field.cpp
                                 monitor/rates.cpp monitor/topic_info.cpp)
add_library(swarm::monitor ALIAS swarm_monitor)
target_link_libraries(swarm_monitor PUBLIC swarm::dds swarm::node_dds swarm_ws PRIVATE swarm_mcap swarm_warnings)
add_executable(swarm-monitor monitor_main.cpp)
target_link_libraries(swarm-monitor PRIVATE swarm::monitor swarm::identity swarm::config swarm_warnings)

# Where a robot is put together: the honest node and a Byzantine robot's faulty minds.
add_library(swarm_robots STATIC robots.cpp)
add_library(swarm::robots ALIAS swarm_robots)
target_link_libraries(swarm_robots PUBLIC swarm::robot PRIVATE swarm::byzantine swarm_warnings)

# The in-process runner: world core + robot cores + an in-memory bus (no DDS).
add_library(swarm_sim STATIC sim/in_process_swarm.cpp)
add_library(swarm::sim ALIAS swarm_sim)
target_link_libraries(swarm_sim PUBLIC swarm::world_drive swarm::robot_drive PRIVATE swarm::robots swarm_warnings)

# ... one whole run into a run directory (swarm-sim's body, and the in-process scenario tests) ...
add_library(swarm_sim_run STATIC sim/sim_run.cpp)
add_library(swarm::sim_run ALIAS swarm_sim_run)
target_link_libraries(swarm_sim_run PUBLIC swarm::sim PRIVATE swarm::world_io swarm::metrics_io swarm::identity swarm::config
                      swarm_warnings)

# ... and the tool.
add_executable(swarm-sim sim_main.cpp)
target_link_libraries(swarm-sim PRIVATE swarm::sim_run swarm::progress swarm::world_io swarm::config swarm_warnings)
target_compile_definitions(swarm-sim PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Progress while a run runs, from its directory's files: swarm-sim's, and swarm-progress for
# launch/swarm.sh.
add_library(swarm_progress STATIC progress/progress.cpp)
add_library(swarm::progress ALIAS swarm_progress)
target_link_libraries(swarm_progress PUBLIC swarm::common PRIVATE swarm::json swarm_warnings)
add_executable(swarm-progress progress_main.cpp)
target_link_libraries(swarm-progress PRIVATE swarm::progress swarm::config swarm_warnings)

# The paper's metrics (Section 5): a pure library over per-robot records ...
add_library(swarm_metrics STATIC metrics/metrics.cpp)
add_library(swarm::metrics ALIAS swarm_metrics)
target_link_libraries(swarm_metrics PUBLIC swarm::scenario PRIVATE swarm_warnings)

# ... the edge that reads a run directory's logs and writes result.json and heads.txt ...
add_library(swarm_metrics_io STATIC metrics/run_logs.cpp metrics/heads.cpp metrics/result_keys.cpp)
add_library(swarm::metrics_io ALIAS swarm_metrics_io)
target_link_libraries(swarm_metrics_io PUBLIC swarm::metrics swarm::json
                      PRIVATE swarm::event_fields swarm::log_fields swarm_warnings)

# ... and the tool.
add_executable(swarm-metrics metrics_main.cpp)
target_link_libraries(swarm-metrics PRIVATE swarm::metrics_io swarm::config swarm::chain_files swarm::robot
                      swarm_warnings)
