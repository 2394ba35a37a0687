<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The Fast DDS Discovery Server of a multi-host uavsim run, UDPv4 only (no
  shared memory: it would reach processes of other namespaces or containers
  on the same machine that the network does not). The clients select it with
  their discovery-server option (ADDR:PORT) (see dds/discovery.hpp). Start it with
    fastdds discovery -i 0 -l ADDR -p 11811 -x config/dds/uavsim_discovery_server.xml
  -i, -l and -p override the values here; -i N gives the GUID prefix the
  clients expect for the N-th entry of their server list.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>uavsim.udpv4</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="uavsim.discovery_server" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>uavsim.udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>30</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
