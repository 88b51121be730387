# The validated scenario structs (pure, what cores see) ...
add_library(swarm_scenario INTERFACE)
add_library(swarm::scenario ALIAS swarm_scenario)
target_link_libraries(swarm_scenario INTERFACE swarm::common)

# Strict YAML reading (whole files, lines, exact scalars), shared by the loader and the chain's
# genesis file (node/chain_files).
add_library(swarm_yaml_read STATIC yaml_read.cpp)
add_library(swarm::yaml_read ALIAS swarm_yaml_read)
target_include_directories(swarm_yaml_read PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_yaml_read PUBLIC yaml-cpp PRIVATE swarm_warnings)

# ... and the YAML loader that produces them (with genesis_file, the only code that sees yaml-cpp).
add_library(swarm_config STATIC loader.cpp fields.cpp command_line.cpp doubts.cpp)
add_library(swarm::config ALIAS swarm_config)
target_link_libraries(swarm_config PUBLIC swarm::scenario PRIVATE swarm::yaml_read yaml-cpp swarm_warnings)
# Where the shipped comm profiles (config/comm/NAME.yaml) are, for configs that name one.
target_compile_definitions(swarm_config PRIVATE SWARM_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
