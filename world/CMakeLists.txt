# Pure core: no DDS, no yaml-cpp, no clock.
add_library(swarm_world_core STATIC
    core/arena.cpp
    core/collision.cpp
    core/ground.cpp
    core/intersect.cpp
    core/kinematics.cpp
    core/line_of_sight.cpp
    core/link_mask.cpp
    core/placement.cpp
    core/proximity.cpp
    core/range_and_bearing.cpp
    core/spatial_grid.cpp
    core/world.cpp
)
add_library(swarm::world_core ALIAS swarm_world_core)
target_link_libraries(swarm_world_core PUBLIC swarm::scenario PRIVATE swarm_warnings)

add_library(swarm_world_dds STATIC
    dds/world_adapter.cpp
    dds/trace_writer.cpp
    dds/world_msgs.cpp
)
add_library(swarm::world_dds ALIAS swarm_world_dds)
target_link_libraries(swarm_world_dds PUBLIC swarm::world_core swarm::dds PRIVATE swarm_warnings)

add_executable(swarm-world main.cpp)
target_link_libraries(swarm-world PRIVATE swarm::world_dds swarm::config swarm_warnings)
