# launch/sweep.sh --executor slurm|parallel against the local executor (issue 29): a one-node
# Slurm cluster from Debian's slurm-wlm and munge (slurm_local.sh), each in a private network
# namespace, so its daemons' ports are its own. Skipped (77) only when the binaries are absent.
foreach(mode_name IN ITEMS "slurm;ASweepThroughASlurmArrayWritesTheLocalExecutorsRunsAndRefusesAnotherSpec"
                           "resume;AnArrayCutMidwayByScancelOrCtrlCResumesToTheLocalExecutorsRuns"
                           "parallel;ASweepThroughGnuParallelWritesTheLocalExecutorsRuns"
                           "swarm;ASwarmRunAsOneSlurmJobWritesSwarmSimsBytes")
    list(GET mode_name 0 mode)
    list(GET mode_name 1 name)
    add_test(NAME system.Cluster.${name}
             COMMAND bash ${PROJECT_SOURCE_DIR}/test/system/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/executors_test.sh
                     ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${mode})
    set_tests_properties(system.Cluster.${name} PROPERTIES LABELS system TIMEOUT 300 PROCESSORS 2 SKIP_RETURN_CODE 77)
endforeach()
