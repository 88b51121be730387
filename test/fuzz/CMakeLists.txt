# libFuzzer targets (issue 10): each feeds the fuzzer's bytes to the project's code and checks
# invariants (see each file's header). Built only with -DSWARM_FUZZ=ON (clang, every library
# instrumented: see the top CMakeLists.txt); test/fuzz/run.sh builds them into build-fuzz/ and
# runs each on its corpus (test/fuzz/corpus/NAME/).
add_custom_target(fuzz_targets)
function(swarm_fuzz_target name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} swarm_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${name})
endfunction()

swarm_fuzz_target(chain_codec LIBS swarm::chain)
swarm_fuzz_target(chain_rules LIBS swarm::chain)
swarm_fuzz_target(sync_node LIBS swarm::sync swarm::trigger)
swarm_fuzz_target(config_loader LIBS swarm::config swarm::yaml_read swarm::robot)
swarm_fuzz_target(event_log LIBS swarm::metrics_io)
swarm_fuzz_target(json LIBS swarm::json)

# Writes chain_codec's seeds from the unit fixture and the default scenario (run by hand).
add_executable(chain_seeds chain_seeds.cpp)
target_link_libraries(chain_seeds PRIVATE swarm::chain swarm::robot swarm::config swarm_warnings)
target_compile_definitions(chain_seeds PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
