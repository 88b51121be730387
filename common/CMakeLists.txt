# Plain value types shared by every core: geometry, the robot's sensor/actuation values, seeded RNG.
add_library(swarm_common INTERFACE)
add_library(swarm::common ALIAS swarm_common)
target_include_directories(swarm_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_common INTERFACE Eigen3::Eigen)

# The one JSON codec: event lines, the fire log, the world summary, the stats and result.json.
add_library(swarm_json STATIC json.cpp)
add_library(swarm::json ALIAS swarm_json)
target_include_directories(swarm_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_json PRIVATE swarm_warnings)
