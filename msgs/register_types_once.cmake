# fastddsgen 2.x makes every generated constructor call registerSwarmTypes(), which looks up
# and re-adds all of the IDL's TypeObjects under the factory's lock: a chain message with its
# blocks and neighbours built that many times per sample. Measured with perf on 84 robot
# processes, it and the allocations it makes were the largest share of a node's CPU. Each
# participant registers the types once (msgs/participant.cpp), so the calls are cut here.
#   cmake -DFILE=Swarm.cxx -P register_types_once.cmake
file(READ "${FILE}" source)
set(call "\n    // Just to register all known types\n    registerSwarmTypes();\n")
string(FIND "${source}" "${call}" found)
if(found EQUAL -1)
    message(FATAL_ERROR "${FILE}: no constructor calls registerSwarmTypes(); has fastddsgen changed what it generates?")
endif()
string(REPLACE "${call}" "\n" source "${source}")
file(WRITE "${FILE}" "${source}")
