# Pure core: no DDS, no yaml-cpp, no clock.
add_library(swarm_world_core STATIC
    core/arena.cpp
    core/collision.cpp
    core/ground.cpp
    core/intersect.cpp
    core/kinematics.cpp
    core/line_of_sight.cpp
    core/link_mask.cpp
    core/link_script.cpp
    core/placement.cpp
    core/proximity.cpp
    core/range_and_bearing.cpp
    core/spatial_grid.cpp
    core/world.cpp
)
add_library(swarm::world_core ALIAS swarm_world_core)
target_link_libraries(swarm_world_core PUBLIC swarm::scenario PRIVATE swarm_warnings)

# Edge: the world trace file (shared by swarm-world and swarm-sim).
add_library(swarm_world_io STATIC io/trace_writer.cpp io/link_script_file.cpp io/fire_log.cpp)
add_library(swarm::world_io ALIAS swarm_world_io)
target_link_libraries(swarm_world_io PUBLIC swarm::world_core PRIVATE swarm_warnings)

add_library(swarm_world_dds STATIC
    dds/world_adapter.cpp
    dds/world_msgs.cpp
)
add_library(swarm::world_dds ALIAS swarm_world_dds)
target_link_libraries(swarm_world_dds PUBLIC swarm::world_core swarm::world_io swarm::dds PRIVATE swarm_warnings)

add_executable(swarm-world main.cpp)
target_link_libraries(swarm-world PRIVATE swarm::world_dds swarm::config swarm_warnings)

# The in-process runner: world core + robot cores + an in-memory bus (no DDS).
add_library(swarm_sim STATIC sim/in_process_swarm.cpp)
add_library(swarm::sim ALIAS swarm_sim)
target_link_libraries(swarm_sim PUBLIC swarm::world_core swarm::robot PRIVATE swarm_warnings)

add_executable(swarm-sim sim_main.cpp)
target_link_libraries(swarm-sim PRIVATE swarm::sim swarm::world_io swarm::chain_files swarm::config swarm_warnings)

# The paper's metrics (Section 5): a pure library over per-robot records ...
add_library(swarm_metrics STATIC metrics/metrics.cpp)
add_library(swarm::metrics ALIAS swarm_metrics)
target_link_libraries(swarm_metrics PUBLIC swarm::scenario PRIVATE swarm_warnings)

# ... the edge that reads a run directory's logs and writes result.json ...
add_library(swarm_metrics_io STATIC metrics/run_logs.cpp metrics/json.cpp)
add_library(swarm::metrics_io ALIAS swarm_metrics_io)
target_link_libraries(swarm_metrics_io PUBLIC swarm::metrics PRIVATE swarm_warnings)

# ... and the tool.
add_executable(swarm-metrics metrics_main.cpp)
target_link_libraries(swarm-metrics PRIVATE swarm::metrics_io swarm::config swarm_warnings)
