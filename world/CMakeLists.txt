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

# Edge: the world's files (trace, fire log, link scripts) and their field names, shared by
# swarm-world and swarm-sim.
# The fire log's and the world summary's field names (header-only): the world writes them, the
# metrics read them.
add_library(swarm_log_fields INTERFACE)
add_library(swarm::log_fields ALIAS swarm_log_fields)
target_include_directories(swarm_log_fields INTERFACE ${PROJECT_SOURCE_DIR})

add_library(swarm_world_io STATIC io/trace_writer.cpp io/link_script_file.cpp io/fire_log.cpp io/arena_file.cpp)
add_library(swarm::world_io ALIAS swarm_world_io)
target_link_libraries(swarm_world_io PUBLIC swarm::world_core PRIVATE swarm::json swarm::log_fields swarm_warnings)

# The world's side of a tick, in one order for both transports (the in-process bus and DDS),
# with the clock injected: no DDS, no threads.
add_library(swarm_world_drive STATIC drive/world_driver.cpp)
add_library(swarm::world_drive ALIAS swarm_world_drive)
target_link_libraries(swarm_world_drive PUBLIC swarm::world_core swarm::world_io PRIVATE swarm_warnings)

add_library(swarm_world_dds STATIC
    dds/world_adapter.cpp
    dds/world_msgs.cpp
    dds/world_summary.cpp
)
add_library(swarm::world_dds ALIAS swarm_world_dds)
target_link_libraries(swarm_world_dds PUBLIC swarm::world_drive swarm::dds
                      PRIVATE swarm::json swarm::log_fields swarm_warnings)
