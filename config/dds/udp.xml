<?xml version="1.0" encoding="UTF-8"?>
<!-- dds.profile: udp. UDPv4 only, on loopback: every byte between the run's processes is a UDP
     datagram on lo, which tshark decodes (README "Packet capture"); and the transport of a swarm
     spread over hosts, whose address replaces 127.0.0.1 (msgs/participant.cpp). Its participant profile is
     named as the file is, "udp"; its transport ids begin so, as Fast DDS keeps one table per process. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
    <profiles>
        <transport_descriptors>
            <transport_descriptor>
                <transport_id>udp_udp</transport_id>
                <type>UDPv4</type>
                <interfaceWhiteList>
                    <address>127.0.0.1</address>
                </interfaceWhiteList>
            </transport_descriptor>
        </transport_descriptors>
        <participant profile_name="udp">
            <rtps>
                <userTransports>
                    <transport_id>udp_udp</transport_id>
                </userTransports>
                <useBuiltinTransports>false</useBuiltinTransports>
            </rtps>
        </participant>
    </profiles>
</dds>
