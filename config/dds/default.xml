<?xml version="1.0" encoding="UTF-8"?>
<!-- dds.profile: default. Every participant of a run on one host: shared memory between its
     processes, and UDPv4 on loopback beside it (monitors, other vendors, a second host's tools).
     Shared memory carries same-host data, so a packet capture sees only discovery: use udp.
     The participant adds what a run decides (msgs/participant.cpp): its name and participant id,
     the unicast discovery peers, the announcement period, and the host address of a swarm spread
     over hosts, which replaces 127.0.0.1 here. Its participant profile is named as the file
     is, "default"; its transport ids begin so, as Fast DDS keeps one table per process. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
    <profiles>
        <transport_descriptors>
            <transport_descriptor>
                <transport_id>default_shm</transport_id>
                <type>SHM</type>
            </transport_descriptor>
            <transport_descriptor>
                <transport_id>default_udp</transport_id>
                <type>UDPv4</type>
                <interfaceWhiteList>
                    <address>127.0.0.1</address>
                </interfaceWhiteList>
            </transport_descriptor>
        </transport_descriptors>
        <participant profile_name="default">
            <rtps>
                <userTransports>
                    <transport_id>default_shm</transport_id>
                    <transport_id>default_udp</transport_id>
                </userTransports>
                <useBuiltinTransports>false</useBuiltinTransports>
            </rtps>
        </participant>
    </profiles>
</dds>
