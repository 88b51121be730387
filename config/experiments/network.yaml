# How the imposed delay Δt depends on the network (issue 27; the paper's Section 6 leaves it open).
# One sweep per network point, each the grid below; then Δt_95 and Δt_99 of every point and cell
# in DIR/delta-t.csv and delta-t.md (launch/sweep/delta_t.py). Run it with
#   launch/sweep.sh config/experiments/network.yaml --out runs/network
# (resumable; --reps 10 for a first look). Format: config/experiments/README.md, "Network axes".

name: network
base: ../default.yaml        # comm.profile: geth, the paper's network: the points below vary it
seed: 1                      # the same seeds at every point: the networks are compared run for run

# A principled subset of Table 1: densities 2, 4 and 6 span the hop count at the fire (density 1
# is mostly partitioned, docs/network.md "Partitions", and says more about partitions than about
# links), and arenas 7 and 14 m² the distance the chain must cross; 28 m² costs three times the
# sim time of 7 m² per run for the same question.
arenas: [7, 14]
densities: [2, 4, 6]
# Δt_99 is the smallest Δt with at most 1 % failures from there on. Even with no failure at all,
# its interval's upper end is finite only from 381 runs per cell that completed the A-GLBS, Δt_95's
# from 73 (launch/sweep/delta_t.py): 100 bound Δt_95; --reps 400 bounds Δt_99 too, in four times
# the time (delta-t.md marks the intervals still too wide).
repetitions: 100

# Beyond the paper's 30 s: a slow network needs more. Every run runs at the largest Δt.
delays: {from: 0.5, to: 60.0, step: 0.5}
# The paper's caps (paper.yaml) plus the longer largest Δt; an auto point's runs get the rest of
# its largest bound on top (config/experiments/README.md).
duration: {7: 400, 14: 700}
stop_after_ready: {margin: 10}

# The network points. Each design's lists are crossed, the designs are joined; the points run in
# this order. First the comparison of a swarm that picks its own Δt (glbs.imposed_delay: auto)
# with the best fixed Δt (launch/sweep/auto_delay.py: DIR/auto-delay.md): five networks, each
# with its auto twin (the same seeds), the three profiles and two that none of them covers.
# Then one factor at a time around geth (its value is each list's second), so that a model fitted
# on them sees each parameter's own effect; the profiles and the two others change several
# parameters at once and are the points a model must predict without having been fitted on them.
networks:
  - {}                                            # geth itself: latency 0.25 + U(0, 0.5) s, set-up 1 s
  - {comm.profile: [ideal, radio]}
  - {comm.latency: 1.0, comm.jitter: 1.0, comm.loss: 0.2}       # a slow, lossy link
  - {comm.latency: 0.05, comm.jitter: 0.05, comm.setup_delay: 5.0}  # a fast link with a long set-up
  - {glbs.imposed_delay: auto}                    # each of the five again, the swarm choosing Δt
  - {comm.profile: [ideal, radio], glbs.imposed_delay: auto}
  - {comm.latency: 1.0, comm.jitter: 1.0, comm.loss: 0.2, glbs.imposed_delay: auto}
  - {comm.latency: 0.05, comm.jitter: 0.05, comm.setup_delay: 5.0, glbs.imposed_delay: auto}
  - {comm.latency: [0.0, 0.5, 1.0, 2.0]}          # s per hop, fixed part
  - {comm.jitter: [0.0, 1.0, 2.0]}                # s per hop, uniform extra
  - {comm.setup_delay: [0.0, 2.0, 4.0]}           # s after contact before a link carries anything
  - {comm.loss: [0.05, 0.1, 0.3]}                 # share of messages lost per hop
  - {comm.bandwidth: [2000.0, 12500.0]}           # bytes/s per link (0: unlimited, geth's TCP)

set:
  glbs.r_est: 4              # R_est; paper, Table 1
  glbs.delta_r_sync: 2       # ΔR_sync; paper, Table 1
  glbs.delta_r_async: 1      # ΔR_async; paper, Table 1
  clock.mode: lockstep
