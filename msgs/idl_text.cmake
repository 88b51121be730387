# Writes OUT, a header that holds IN (msgs/Swarm.idl) as a string: an MCAP recording carries the
# IDL as its schemas' text (run/monitor/mcap_recording.cpp), so that any reader decodes it.
file(READ ${IN} text)
string(FIND "${text}" ")swarm_idl\"" clash)
if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${IN} holds the raw string's delimiter )swarm_idl\"")
endif()
file(WRITE ${OUT}.tmp "#pragma once\n// Generated from msgs/Swarm.idl by msgs/idl_text.cmake.\nnamespace swarm::msgs {\ninline constexpr char swarm_idl[] = R\"swarm_idl(${text})swarm_idl\";\n}\n")
file(RENAME ${OUT}.tmp ${OUT})
