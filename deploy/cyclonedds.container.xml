<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS between containers: multicast rarely crosses container networks, so
     discovery is unicast to named peers. Cyclone expands the environment:
       FLOCKXR_DDS_INTERFACE  the network interface (default eth0, a compose network's)
       FLOCKXR_DDS_PEER       a peer to announce to (default: the compose service `server`);
                              the server learns the fleets from their announcements. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="${FLOCKXR_DDS_INTERFACE:-eth0}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers><Peer Address="${FLOCKXR_DDS_PEER:-server}"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
