<?xml version="1.0" encoding="UTF-8" ?>
<!--
Eclipse Cyclone DDS 0.10 on this host's loopback only: the configuration of EVERY Cyclone
process in this folder, given as CYCLONEDDS_URI=file://<this file> (the programs refuse to
start without CYCLONEDDS_URI). Without a configuration Cyclone sends SPDP multicast on every
interface, which our network rules forbid (config/dds/evtol_loopback.xml: no multicast).

- Interface 127.0.0.1 only, never used for multicast; AllowMulticast false: SPDP goes
  only to the peers below, and no multicast address is advertised or joined.
- Peer 127.0.0.1 without a port: Cyclone probes the unicast discovery ports of participant
  indices 0 .. MaxAutoParticipantIndex - 1 (q_addrset.c, add_addresses_to_addrset), and picks
  its own index in 0 .. MaxAutoParticipantIndex (q_init.c). Fast DDS's profile probes
  participant ids 0..31 (maxInitialPeersRange 32), so 31 keeps Cyclone's own index where Fast
  DDS looks; a Fast DDS participant with id 31 is still found: its SPDP reaches Cyclone,
  which answers it by unicast (Internal/UnicastResponseToSPDPMessages, on by default).
- Participant lease 2 s, as our profiles (idl/README.md, "Liveliness"): a crashed Cyclone
  process's endpoints are gone from its peers within 2 s (its writers' liveliness, 1 s, is
  set on each writer).
- Cyclone 0.10 binds its receive sockets to the wildcard address (ddsi_udp.c,
  DDSI_TRAN_QOS_RECV_UC: bind_to_any), with no option to narrow it; it sends only from
  127.0.0.1 to the loopback locators it learns.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="false" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <EnableMulticastLoopback>false</EnableMulticastLoopback>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1" />
      </Peers>
      <LeaseDuration>2 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
