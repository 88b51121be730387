add_subdirectory(unit)
add_subdirectory(system)
add_subdirectory(bench)
add_subdirectory(interop)
add_subdirectory(cluster)
if(SWARM_FUZZ)
    add_subdirectory(fuzz)
endif()

# The folder tree is the architecture: includes only go down a layer.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit)

# One style: .clang-format.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit)

# Golden runs: swarm-sim's bytes for a few scenarios, captured before issue 26's refactoring. Not
# "unit": it needs the programs, which the sanitized build (unit_tests only) does not make.
add_test(NAME golden.SwarmSimWritesTheGoldenBytesOfEveryGoldenRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(golden.SwarmSimWritesTheGoldenBytesOfEveryGoldenRun PROPERTIES LABELS golden TIMEOUT 300)

# Every document the tree cites is in the tree (the design is docs/design.md).
add_test(NAME doc_links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_links PROPERTIES LABELS unit)

# The sweep and the pictures read result.json's keys and the log lines' fields from
# run/metrics/schema.json: it must be what swarm-metrics exports (regenerate:
# build/run/swarm-metrics --schema > run/metrics/schema.json).
add_test(NAME metrics.TheSchemaThePythonToolsReadIsTheOneSwarmMetricsExports
         COMMAND bash -c "diff -u '${PROJECT_SOURCE_DIR}/run/metrics/schema.json' <('${PROJECT_BINARY_DIR}/run/swarm-metrics' --schema)")
set_tests_properties(metrics.TheSchemaThePythonToolsReadIsTheOneSwarmMetricsExports PROPERTIES LABELS golden)

# The sweep's pure Python parts (network axes, Δt_q estimates, auto against fixed Δt): Debian's python3 with numpy and
# python3-yaml, which build.sh installs; no programs, no root.
add_test(NAME sweep.NetworkAxesDeltaTEstimatesAndTheAutoDelayComparison
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/sweep -v)
set_tests_properties(sweep.NetworkAxesDeltaTEstimatesAndTheAutoDelayComparison PROPERTIES LABELS sweep TIMEOUT 120)
