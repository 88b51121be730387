# The ideal network: the original delivery rule (docs/network.md). A chain message sent during tick k reaches
# every linked neighbour at the start of tick k+1, whatever its size; nothing is lost, a link
# carries messages from the first tick of contact. Use it to separate the chain's own delays
# (block period, sealing turns, partitions) from the network's.
comm:
  setup_delay: 0.0
  latency: 0.0
  jitter: 0.0
  direct_latency: 0.0
  direct_jitter: 0.0
  bandwidth: 0.0        # unlimited
  queue: 65536.0        # unused without a bandwidth
  loss: 0.0
