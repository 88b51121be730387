# The validated scenario structs (pure, what cores see) ...
add_library(swarm_scenario INTERFACE)
add_library(swarm::scenario ALIAS swarm_scenario)
target_link_libraries(swarm_scenario INTERFACE swarm::common)

# ... and the YAML loader that produces them (the only code that sees yaml-cpp).
add_library(swarm_config STATIC loader.cpp command_line.cpp)
add_library(swarm::config ALIAS swarm_config)
target_link_libraries(swarm_config PUBLIC swarm::scenario PRIVATE yaml-cpp swarm_warnings)
# Where the shipped comm profiles (config/comm/NAME.yaml) are, for configs that name one.
target_compile_definitions(swarm_config PRIVATE SWARM_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
