# Plain value types shared by every core: geometry, the robot's sensor/actuation values, seeded RNG.
add_library(swarm_common INTERFACE)
add_library(swarm::common ALIAS swarm_common)
target_include_directories(swarm_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_common INTERFACE Eigen3::Eigen)
