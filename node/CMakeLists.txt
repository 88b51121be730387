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
