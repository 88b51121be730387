# A real robot radio instead of the paper's emulated geth network: an IEEE 802.15.4 module (the
# kind an e-puck extension board or an XBee carries) sending the chain messages themselves.
# (The e-puck's range-and-bearing board carries only a few bytes per message at ~10 Hz: far too
# little for 0.5-2 kB blocks, so it only decides who is in range, as in the paper.)
comm:
  # No connection to set up, but a neighbour is known only from its beacons: one beacon period of
  # the sync protocol's presence announcements, taken as 0.2 s.
  setup_delay: 0.2
  # 802.15.4 at 2.4 GHz: 250 kbit/s raw; after CSMA/CA back-off, acknowledgements, headers and
  # the 127-byte frame limit an application gets roughly 100 kbit/s on an uncontended link
  # (Latré et al., "Throughput and delay analysis of unslotted IEEE 802.15.4", 2006, report a
  # maximum of ~160 kbit/s; contention with neighbours halves it). 12.5 kB/s per directed link.
  bandwidth: 12500.0
  # A few milliseconds per frame for access and transmission; a 1 kB block is 9 frames.
  latency: 0.01
  jitter: 0.02
  # A message sent straight to a neighbour (the local trigger's countdown) takes the same radio.
  direct_latency: 0.01
  direct_jitter: 0.02
  # A radio's send buffer is small: 16 kB, about 1.3 s of traffic. What does not fit is dropped.
  queue: 16384.0
  # Packet error rate near the edge of the range: a few percent even with retries; 5 %.
  loss: 0.05
