<!-- The Cyclone configuration the DDS bridges generated before 2026-12-22 (Cyclone's adaptive
     writer watermark, starting at 30 kB), for the A/B in docs/benchmarks/transport.md:
     bench_dds_latency --cyclone-config bench/transport/cyclone_adaptive_whc.xml -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>62KiB</MaxMessageSize>
      <FragmentSize>60KiB</FragmentSize>
    </General>
    <Discovery>
      <Peers><Peer address="127.0.0.1"/></Peers>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="8192KiB"/>
      <SocketSendBufferSize min="default" max="2048KiB"/>
      <Watermarks><WhcHigh>4096KiB</WhcHigh></Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
