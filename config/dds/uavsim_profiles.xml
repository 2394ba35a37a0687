<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of every uavsim participant and endpoint. Every process loads this file
  (the file given with the profiles option, else FASTRTPS_DEFAULT_PROFILES_FILE,
  loaded with load_profiles()) and refuses to start if a profile named here is missing.
  Profile names: uavsim.participant, uavsim.<topic>.writer, uavsim.<topic>.reader.
  Durations are DDS Duration_t (sec + nanosec).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Discovery bounded under ~1 s (FASTDDS_NOTES.md); a killed peer is
         dropped when its 30 s lease expires. Every participant announces
         itself to every other one each leaseAnnouncement (multicast: N^2
         receptions); 1 s halves that against 0.5 s, which mattered at
         64-128 participants on 2 cores (docs/PERFORMANCE.md). The lease is
         30 s, not 5 s: with 128 clients on a loaded 2-core machine the
         Discovery Server's socket overflowed (10 000 datagrams dropped in a
         run), it let live clients' 5 s leases lapse and told the world they
         had left (agents declared lost at once: a wrong result), and a
         client dropped so lost its endpoints at the server for good (a
         128-agent join that never completed). A killed agent is declared
         lost by the world's step deadline, not by the lease
         (docs/PERFORMANCE.md). -->
    <!-- mutation_tries (all three participant profiles): Fast DDS 2.9 gives
         every process participant id 0 and, when a well-known unicast port of
         the domain is taken, tries the next one (+2) up to mutation_tries
         times (default 100). The 101st participant of a domain on one host
         (or network namespace) then opens no unicast port: it is announced
         but nobody can answer it (a 128-agent start: the world, started
         last, saw 0 of 128 agents). 400 covers 128 agents, the world, the
         monitor and spares. Ports beyond the 120th participant lie in the
         next domain's range, so a 128-participant run keeps domain+1 free
         (tests/domains.cmake). -->
    <!-- Multi-host discovery (dds/discovery.hpp): the discovery-server option
         (HOST[:PORT],...) (env UAVSIM_DISCOVERY_SERVER) selects
         uavsim.participant.discovery_client, the peers option (HOST[:PORT],...) (env
         UAVSIM_PEERS) uavsim.participant.initial_peers; the addresses come
         from the option. Both are UDPv4 only: shared memory would bypass the
         network (containers or namespaces with a separate /dev/shm discover
         each other and then exchange nothing), and a process refuses a
         multi-host profile that is not UDP only. The default profile
         (multicast discovery) is UDP only too: shared memory cost every
         process 2.4 MB more resident memory at 8 agents, 3.4 MB at 16 and
         5.2 MB at 32, growing with each peer's segment it maps (issue 11's
         25 MB), for 1.5-2.4 % more steps/s at 8-16 agents and 7 % at 32
         (docs/PERFORMANCE.md section 13). maxInitialPeersRange: a peer
         given without a port is tried on the discovery ports of the first 32
         participants of the domain on that host. -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>uavsim.udpv4</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="uavsim.participant">
      <rtps>
        <userTransports><transport_id>uavsim.udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <mutation_tries>400</mutation_tries>
          <discovery_config>
            <leaseDuration><sec>30</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="uavsim.participant.discovery_client">
      <rtps>
        <userTransports><transport_id>uavsim.udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <mutation_tries>400</mutation_tries>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <!-- Ping the servers every 0.2 s until matched (default 0.45 s). -->
            <clientAnnouncementPeriod><sec>0</sec><nanosec>200000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>30</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="uavsim.participant.initial_peers">
      <rtps>
        <userTransports><transport_id>uavsim.udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <mutation_tries>400</mutation_tries>
          <discovery_config>
            <leaseDuration><sec>30</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- join: agent/monitor -> world, keyed by instance id; a late world still
         sees who is there. -->
    <data_writer profile_name="uavsim.join.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- A lost delivery is repaired after the next periodic heartbeat
             (default 3 s; sent only while a reader has not acknowledged). -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="uavsim.join.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- assign: world -> agent, keyed by the agent's instance id. -->
    <data_writer profile_name="uavsim.assign.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- A lost delivery is repaired after the next periodic heartbeat
             (default 3 s; sent only while a reader has not acknowledged). -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <!-- The reader keeps 16 per agent: a monitor starved of CPU for longer
         than a run (Monte Carlo serves runs back to back) must still see
         every run's assignment, not only the latest. Assignments carry the
         scenario text (unbounded): dynamic history memory, since the
         preallocated pool for 4096 of them cost every agent about 6 MB. -->
    <data_reader profile_name="uavsim.assign.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- tick: world -> all. Lockstep means at most one tick is in flight for
         the agents, but the monitor may fall behind a fast run: depth 256
         lets the 0.1 s heartbeat repair a lost delivery to it. The writer
         offers a 1 s liveliness (another vendor's reader may ask for it);
         our readers do not track it (uavsim.tick.reader). -->
    <data_writer profile_name="uavsim.tick.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <!-- No heartbeat on every sample: readers would answer each with an
             ACKNACK (a wake-up of the writer's process per delivery). The
             periodic heartbeat below repairs a loss within ~0.1 s. -->
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <times>
        <!-- Nack suppression 30 ms (the default is 0). Every sample sent
             to a reliable reader stays "underway" until this timer fires;
             with 0 it has expired by the next write, so every write re-arms
             it and wakes the event thread (Fast DDS 2.9,
             ReaderProxy::from_unsent_to_status): a wake-up per sample in
             every writing process. With 30 ms a write finds it running. A
             NACK that comes within 30 ms of a sample's sending is ignored,
             and the reader asks again at the next heartbeat (0.1 s).
             docs/PERFORMANCE.md section 12. -->
        <nackSupressionDuration><sec>0</sec><nanosec>30000000</nanosec></nackSupressionDuration>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="uavsim.tick.reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <!-- No liveliness requested (the default: an infinite lease), although
             the writer offers 1 s. A reader that tracks a writer's lease
             re-arms its liveliness timer on every sample it receives (Fast
             DDS 2.9, LivelinessManager::assert_liveliness): a wake-up of the
             event thread per tick in every agent and monitor. Without it the
             8-agent lockstep ran 947.8 against 799.3 steps/s (median of 5
             interleaved pairs, docs/PERFORMANCE.md section 9). A killed world
             is still noticed: no tick for the adaptive deadline
             (dds::WorldWatchdog, 3 s floor while runs are fast), or its
             participant's lease. Taken back once because a monitor's record
             then lost states under 5 % loss; that was the lossy test
             transport's own stall (PERFORMANCE.md section 10): with loss per
             datagram, 30 stress rounds passed. -->
      </qos>
    </data_reader>

    <!-- state: agent -> world (and a monitor with state feed agents, and
         the agents with peer-to-peer delivery), keyed by agent id. The world and the agents
         consume states k and k+1 only (lockstep), but the monitor records
         every state and may fall behind a fast run (a preempted process, a
         delivery lost and repaired by the 0.1 s heartbeat, i.e. ~150 steps
         of a fast run): depth 256 keeps what it has not acknowledged yet,
         and TRANSIENT_LOCAL hands a late-matched reader the recent samples. -->
    <data_writer profile_name="uavsim.state.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <!-- No heartbeat on every sample: readers would answer each with an
             ACKNACK (a wake-up of the writer's process per delivery). The
             periodic heartbeat below repairs a loss within ~0.1 s. -->
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- No writer liveliness on states (the default: AUTOMATIC, infinite
             lease). An AUTOMATIC lease makes every agent's participant assert
             liveliness to every other participant each announcement period
             (N^2 messages, 67 000/s at 128 agents for 0.25 s), and it did not
             report a SIGKILLed agent faster than the world's deadline anyway.
             Loss detection: the world's adaptive deadline and the 5 s
             participant lease (world/, docs/PERFORMANCE.md). -->
      </qos>
      <times>
        <!-- Nack suppression: as on the tick writer. -->
        <nackSupressionDuration><sec>0</sec><nanosec>30000000</nanosec></nackSupressionDuration>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="uavsim.state.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- steps: world -> monitors, one sample a step with every state the
         world accepted (the monitor's state feed). Like the states: depth
         256 for a monitor that falls behind, TRANSIENT_LOCAL for one matched
         late or restarted; dynamic history memory, since the sample's size
         grows with the agents and their decisions. -->
    <data_writer profile_name="uavsim.steps.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Nack suppression: as on the tick writer. -->
        <nackSupressionDuration><sec>0</sec><nanosec>30000000</nanosec></nackSupressionDuration>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="uavsim.steps.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- event: world -> all; every event must reach the monitor. The world
         keeps its last 1000 events (TRANSIENT_LOCAL) so that a monitor
         restarted mid-run gets those its killed predecessor had not
         committed yet (the SQLite recorder skips what it already holds). -->
    <data_writer profile_name="uavsim.event.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>1000</max_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- A lost delivery is repaired after the next periodic heartbeat
             (default 3 s; sent only while a reader has not acknowledged). -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="uavsim.event.reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>10000</max_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- outcome: world -> all, TRANSIENT_LOCAL: a late reader gets the last runs. -->
    <data_writer profile_name="uavsim.outcome.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- A lost delivery is repaired after the next periodic heartbeat
             (default 3 s; sent only while a reader has not acknowledged). -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="uavsim.outcome.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
