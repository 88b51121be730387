# The slow lossy link of network.yaml (latency 1 s + jitter 1 s per hop, 20 % loss) replayed up to
# 150 s: in network.yaml no Δt up to 60 s reaches 99 % success on it (97.3 % at 60 s over 600
# runs), so its Δt_99, and the best fixed Δt that a swarm choosing its own is held against
# (docs/delta-t.md), lie further out. The same grid and seeds as network.yaml, so its runs are
# network.yaml's slow lossy runs, each run to the longer Δt. Run it with
#   launch/sweep.sh config/experiments/network-slow.yaml --out runs/network-slow

name: network-slow
base: ../default.yaml
seed: 1
arenas: [7, 14]
densities: [2, 4, 6]
repetitions: 100
delays: {from: 0.5, to: 150.0, step: 0.5}
# network.yaml's caps plus the 90 s more of the largest Δt.
duration: {7: 490, 14: 790}
stop_after_ready: {margin: 10}

networks:
  - {comm.latency: 1.0, comm.jitter: 1.0, comm.loss: 0.2}

set:
  glbs.r_est: 4              # R_est; paper, Table 1
  glbs.delta_r_sync: 2       # ΔR_sync; paper, Table 1
  glbs.delta_r_async: 1      # ΔR_async; paper, Table 1
  clock.mode: lockstep
