# System tests: the real swarm-world and swarm-node processes over Fast DDS, started by
# launch/swarm.sh inside a private network namespace with a private /dev/shm (needs root).
add_executable(system_swarm swarm_test.cpp chain_test.cpp fire_test.cpp durable_test.cpp isolation_test.cpp
                            restart_test.cpp scale_test.cpp run_helpers.cpp)
target_link_libraries(system_swarm PRIVATE swarm::metrics_io swarm::chain_files swarm::identity GTest::gtest_main swarm_warnings)
target_compile_definitions(system_swarm PRIVATE
    SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARM_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(system_swarm swarm-world swarm-node)
gtest_discover_tests(system_swarm TEST_PREFIX "system." PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 300 DISCOVERY_TIMEOUT 30)

# A hostile participant for the chain system tests.
add_executable(swarm-inject inject_main.cpp)
target_link_libraries(swarm-inject PRIVATE swarm::node_dds swarm::chain_files swarm::identity swarm::config
                      swarm_warnings)
add_dependencies(system_swarm swarm-inject swarm-intruder swarm-sim swarm-keygen swarm-metrics swarm-monitor)

# A participant that tries to read and write every topic of a secured swarm (security_test.sh).
add_executable(swarm-intruder intruder_main.cpp)
target_link_libraries(swarm-intruder PRIVATE swarm::dds swarm::identity swarm::config swarm_warnings)

# launch/sweep.sh end to end on a tiny grid (swarm-sim in-process: no DDS, no root).
add_test(NAME sweep.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(sweep.end_to_end PROPERTIES LABELS sweep TIMEOUT 300 PROCESSORS 2)

# Every tool against misuse (test/system/cli_test.sh): --help, strict numbers, bounded options,
# messages instead of aborts; no DDS, no root. Then a node without a world (a private namespace).
add_test(NAME cli.EveryToolPrintsItsUsageAndRefusesMisuseWithAClearMessage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(cli.EveryToolPrintsItsUsageAndRefusesMisuseWithAClearMessage PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME system.Tools.ANodeWithoutAWorldSaysSoAndExitsAfterTheStartupTimeout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} no-world)
set_tests_properties(system.Tools.ANodeWithoutAWorldSaysSoAndExitsAfterTheStartupTimeout
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 120)

# A swarm spread over three hosts (network namespaces, veth pairs and a bridge), UDP between them.
add_test(NAME system.Hosts.ASwarmSpreadOverThreeHostsWritesTheBytesOfAOneHostRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/hosts_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(system.Hosts.ASwarmSpreadOverThreeHostsWritesTheBytesOfAOneHostRun
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 180)
add_test(NAME system.Hosts.HostsThatKnowOnlyTheDiscoveryServerWriteTheBytesOfAOneHostRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/hosts_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} server)
set_tests_properties(system.Hosts.HostsThatKnowOnlyTheDiscoveryServerWriteTheBytesOfAOneHostRun
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 180)

# swarm-monitor against a live 3-robot swarm: its verbs, its passivity, and a udp capture that
# tshark decodes (test/system/monitor_test.sh).
foreach(mode_name IN ITEMS "verbs;ListEchoHzChainAndRecordThenReplayWorkOnALiveSwarm"
                           "passive;ARunIsByteIdenticalWithAndWithoutAMonitorAttached"
                           "capture;UnderTheUdpProfileACaptureOnLoHoldsUserDataOfEveryTopic")
    list(GET mode_name 0 mode)
    list(GET mode_name 1 name)
    add_test(NAME system.Monitor.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/monitor_test.sh
                     ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${mode})
    set_tests_properties(system.Monitor.${name} PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 240)
endforeach()

# Clients nobody here wrote, from npm (pinned, test/clients/package-lock.json), installed outside
# the tests' network namespace into the build tree; a test that needs them skips when npm could
# not be reached.
set(SWARM_TEST_CLIENTS ${PROJECT_BINARY_DIR}/test/clients)
add_test(NAME system.Clients.Install COMMAND bash ${PROJECT_SOURCE_DIR}/test/clients/install.sh ${SWARM_TEST_CLIENTS})
set_tests_properties(system.Clients.Install PROPERTIES LABELS system FIXTURES_SETUP npm_clients TIMEOUT 360)
foreach(mode_name IN ITEMS "mcap;AnMcapRecordingOfALiveSwarmDecodesInFoxglovesOwnReadersAndReplaysByteForByte"
                           "foxglove;FoxglovesOwnClientDecodesEveryChannelOfTheLiveBridgeAndTheRunStaysByteIdentical")
    list(GET mode_name 0 mode)
    list(GET mode_name 1 name)
    add_test(NAME system.Monitor.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/monitor_test.sh
                     ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${mode} ${SWARM_TEST_CLIENTS})
    set_tests_properties(system.Monitor.${name} PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 240
                                                           FIXTURES_REQUIRED npm_clients SKIP_RETURN_CODE 77)
endforeach()

# A subscriber of another DDS implementation (Cyclone DDS) reads a live swarm (test/interop/).
add_test(NAME system.Interop.ACycloneDdsSubscriberBuiltFromTheIdlReadsEveryTopicOfALiveSwarm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/interop_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(system.Interop.ACycloneDdsSubscriberBuiltFromTheIdlReadsEveryTopicOfALiveSwarm
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 120)

# DDS Security: a secured swarm puts the fire out as swarm-sim does while intruders try every
# topic (test/system/security_test.sh, with swarm-intruder).
add_test(NAME system.Security.ASecuredSwarmPutsTheFireOutAsInSwarmSimAndNoIntruderReadsOrWritesAnyTopic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(system.Security.ASecuredSwarmPutsTheFireOutAsInSwarmSimAndNoIntruderReadsOrWritesAnyTopic
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 180)

# Secured swarms over shared memory: three 8-robot runs in a row authenticate every pair.
add_test(NAME system.Security.SecuredSwarmsOverSharedMemoryAuthenticateEveryPairAndWriteSwarmSimsLogs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/security_shm_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(system.Security.SecuredSwarmsOverSharedMemoryAuthenticateEveryPairAndWriteSwarmSimsLogs
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 300)

# The picture of a run (launch/picture.py, run by swarm-sim): no DDS, no root.
add_test(NAME picture.ThePageHasOneRobotElementPerRobotAndTheFireAndEveryMilestoneHasAFrame
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/picture_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(picture.ThePageHasOneRobotElementPerRobotAndTheFireAndEveryMilestoneHasAFrame
                     PROPERTIES LABELS sweep TIMEOUT 120)
add_test(NAME picture.InHeadlessChromiumThePageFollowsItsSliderAndItsPlayButtonTurnsToPause
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/picture_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} page
                 ${PROJECT_BINARY_DIR}/test/clients)
set_tests_properties(picture.InHeadlessChromiumThePageFollowsItsSliderAndItsPlayButtonTurnsToPause
                     PROPERTIES LABELS sweep TIMEOUT 120 FIXTURES_REQUIRED npm_clients SKIP_RETURN_CODE 77)

# The README's single-host swarm examples, read from README.md and run as a user pastes them.
add_test(NAME system.Readme.EverySwarmExampleOfTheReadmeEndsWithItsTimelineAndKeepsItsClaim
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(system.Readme.EverySwarmExampleOfTheReadmeEndsWithItsTimelineAndKeepsItsClaim
                     PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 900)
