# The wire contract: IDL → fastddsgen at build time (generated code is never committed).
set(SWARM_MSGS_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(SWARM_MSGS_SOURCES
    ${SWARM_MSGS_GEN}/Swarm.cxx
    ${SWARM_MSGS_GEN}/SwarmPubSubTypes.cxx
    ${SWARM_MSGS_GEN}/SwarmTypeObject.cxx)
# The headers are outputs too: ninja otherwise takes them for plain inputs, judges what includes
# them before fastddsgen rewrites them, and an IDL change left objects built on the old layout
# (segfaults in unit_monitor and unit_msgs after an incremental build).
add_custom_command(
    OUTPUT ${SWARM_MSGS_SOURCES} ${SWARM_MSGS_GEN}/Swarm.h ${SWARM_MSGS_GEN}/SwarmPubSubTypes.h
           ${SWARM_MSGS_GEN}/SwarmTypeObject.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARM_MSGS_GEN}
    COMMAND ${FASTDDSGEN} -typeobject -cs -replace -d ${SWARM_MSGS_GEN} ${CMAKE_CURRENT_SOURCE_DIR}/Swarm.idl
    COMMAND ${CMAKE_COMMAND} -DFILE=${SWARM_MSGS_GEN}/Swarm.cxx -P ${CMAKE_CURRENT_SOURCE_DIR}/register_types_once.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Swarm.idl ${CMAKE_CURRENT_SOURCE_DIR}/register_types_once.cmake
    COMMENT "fastddsgen Swarm.idl"
    VERBATIM)

add_custom_command(
    OUTPUT ${SWARM_MSGS_GEN}/swarm_idl_text.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARM_MSGS_GEN}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/Swarm.idl -DOUT=${SWARM_MSGS_GEN}/swarm_idl_text.hpp
            -P ${CMAKE_CURRENT_SOURCE_DIR}/idl_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Swarm.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl_text.cmake
    COMMENT "Swarm.idl as text"
    VERBATIM)

add_library(swarm_msgs STATIC ${SWARM_MSGS_SOURCES} ${SWARM_MSGS_GEN}/swarm_idl_text.hpp)
add_library(swarm::msgs ALIAS swarm_msgs)
target_include_directories(swarm_msgs SYSTEM PUBLIC ${SWARM_MSGS_GEN})
target_link_libraries(swarm_msgs PUBLIC fastrtps fastcdr)

# The DDS edge shared by every process: loopback participants, topic names and QoS, msg ↔ domain
# conversions, and the typed reader/writer helpers.
add_library(swarm_dds STATIC
    addressee_filter.cpp
    chain_bundle.cpp
    participant.cpp
    process.cpp
    convert.cpp
    sample_json.cpp)
add_library(swarm::dds ALIAS swarm_dds)
target_link_libraries(swarm_dds PUBLIC swarm::msgs swarm::common PRIVATE swarm::json swarm_warnings)

