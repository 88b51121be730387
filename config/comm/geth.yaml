# The paper's set-up: every robot runs a geth node (the ARGoS-blockchain interface of Strobel et
# al., paper refs [30, 31]) and the robots' controllers make geth peers of the robots their
# range-and-bearing board sees. Chain traffic then goes over devp2p/TCP between the nodes' Docker
# containers on one host, so it is not limited by a radio: it is limited by when geth connects
# and by how geth propagates blocks and transactions. The swarmswitch default (docs/network.md).
comm:
  # A geth peer exists only after (a) the controller's next peering step, which adds the new
  # range-and-bearing neighbours with admin.addPeer every 0.5 s (iridia-ulb/blockchain-simulations,
  # controllers/main.py: clocks['peering'] = Timer(0.5)), so 0-0.5 s after contact, and (b) the
  # devp2p RLPx handshake (ECIES auth/ack) plus the eth Status exchange (network id, genesis, head,
  # total difficulty), a few round trips and a geth dial-scheduler pass. We take the sum's upper
  # end, 1.0 s; a contact shorter than that carries nothing, as in the lab.
  setup_delay: 1.0
  # geth's block propagation (eth/handler.go BroadcastBlock): the full block goes to sqrt(peers)
  # at once, the others get only its hash and fetch it through the fetcher, which waits
  # arriveTimeout 500 ms minus gatherSlack 100 ms before asking (eth/fetcher/block_fetcher.go),
  # then a request/response round trip. With the 1-4 peers a robot has, about half of a block's
  # receivers get it at once and half after ~0.5 s. Transactions follow the same pattern since
  # eth/65 (txArriveTimeout 500 ms, eth/fetcher/tx_fetcher.go). Modelled as 0.25 s plus a uniform
  # 0-0.5 s: each message 0.25-0.75 s, mean 0.5 s per hop.
  latency: 0.25
  jitter: 0.5
  # A message a node sends straight to a peer (the local trigger's countdown, as a devp2p message
  # of its own) is written to the peer's TCP connection at once: no fetcher, well under a tick.
  direct_latency: 0.0
  direct_jitter: 0.0
  # TCP between containers on one host: no radio limit. A message is lost only when its link
  # breaks (robots part: geth drops the peer, and what was in flight with it).
  bandwidth: 0.0        # unlimited
  queue: 65536.0        # unused without a bandwidth
  loss: 0.0
