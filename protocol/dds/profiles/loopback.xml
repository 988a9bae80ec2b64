<?xml version="1.0" encoding="UTF-8" ?>
<!-- The XML twin of jointd's built-in loopback-only participant (protocol/dds/participant.cpp).
     Copy it and edit the copy to widen DDS deliberately (docs/dds.md), then start
     `jointd --dds-profile FILE` / `jointctl ... --dds-profile FILE`: the participant profile named
     "jointd" is used as it stands, and nothing of the built-in configuration applies. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>jointd_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- a send buffer (and largest message) below a controller's re-announced beacon, which
             then carries a heartbeat (protocol/dds/presence.hpp, kSendBufferBytes) -->
        <sendBufferSize>40000</sendBufferSize>
        <maxMessageSize>40000</maxMessageSize>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="jointd">
      <rtps>
        <name>jointd_profile</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>jointd_udp</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
