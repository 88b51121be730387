# Interoperability: a subscriber built by another DDS implementation from msgs/Swarm.idl alone.
# Cyclone DDS's idlc also checks that the IDL is conforming IDL (it refuses, e.g., a member that
# differs from its struct's name only in case): a non-conforming Swarm.idl fails the build here.
enable_language(C)
find_package(CycloneDDS REQUIRED) # cyclonedds-dev, which launch/build.sh installs
idlc_generate(TARGET swarm_idl_cyclone FILES ${PROJECT_SOURCE_DIR}/msgs/Swarm.idl DEFAULT_EXTENSIBILITY final)
add_executable(swarm-cyclone-reader cyclone_reader.c)
target_link_libraries(swarm-cyclone-reader PRIVATE swarm_idl_cyclone CycloneDDS::ddsc)
