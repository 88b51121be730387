# The paper's experiment: Table 1 of "Group-level Behavioral Switch in a Robot Swarm Using
# Blockchain", every cell, 30 repetitions. Run it with
#   launch/sweep.sh config/experiments/paper.yaml --out runs/sweep-paper
# Format: config/experiments/README.md.

name: paper
base: ../default.yaml        # the scenario every run starts from (relative to this file)
seed: 1                      # seed of repetition r of cell (area, density): README.md, "Seeds"

arenas: [7, 14, 28]          # m² (arena.area); paper, Table 1
densities: [1, 2, 3, 4, 5, 6]  # robots/m² (swarm.density), N = round(area × density), up to 168; paper, Table 1
repetitions: 30              # per cell; paper, Section 4.3

# Δt (glbs.imposed_delay), s: every value is evaluated from each run by swarm-metrics (`by_delay`,
# docs/metrics.md), so a cell costs 30 runs, not 30 × 281; paper, Table 1.
delays: {from: 2.0, to: 30.0, step: 0.1}

# clock.duration, s of sim time, per arena: the run's cap when the S-GLBS never becomes ready.
# The random walk's search time grows with the area (the density and the fire patch stay the
# same, so the time until somebody drives over the patch scales like area / (N × sweep width)),
# and the walk to the fire and the chain's spread grow with the arena's side (√area). The old
# sweep used 300-900 s; we keep 300 s for 7 m² (the README's default), twice that for 14 m² and
# three times for 28 m², more than the √area scaling of navigation asks, to leave room for sparse
# swarms at density 1, where the chain stalls while the swarm is partitioned (docs/network.md,
# "Partitions"). Measured with the geth comm profile (72 runs, densities 1-6, Dec 2026): t_s2 had
# a median of 98 s and a maximum of 260 s in 7 m², a median of 125 s and a maximum of 262 s in
# 14 m², and 29-401 s in the three of four 28 m² runs that got ready, all inside these caps. A run still not ready at the cap
# counts as `sync_not_ready` (or an earlier failure); the report lists how many.
# With stop_after_ready most runs end far earlier (below).
duration: {7: 300, 14: 600, 28: 900}

# End each run max(delays) + margin s of sim time after the first S-GLBS-ready head (t_s2), or
# at t_a3 / t_s3 if later (swarm-sim --stop-after-ready): every Δt's outcome is known by then.
# The margin covers a ready block that a reorg replaces by a later one (the robots then shoot on
# the later block, docs/metrics.md): 10 s is five block periods. On 12 paired runs every
# milestone and every Δt's outcome equalled the full runs' (0.48× the wall time).
# `stop_after_ready: off` runs every run to its duration.
stop_after_ready: {margin: 10}

# Config overrides for every run, as `--set key=value`. Table 1's parameters are the base config's
# defaults already; they are repeated here so that the experiment says them whatever the base.
set:
  glbs.r_est: 4              # R_est; paper, Table 1
  glbs.delta_r_sync: 2       # ΔR_sync; paper, Table 1
  glbs.delta_r_async: 1      # ΔR_async; paper, Table 1
  fire.diameter: 0.60        # m, fire patch 60 cm; paper, Table 1
  comm.range: 0.40           # m, communication range 40 cm; paper, Table 1
  comm.line_of_sight: true   # paper, Section 4.3
  clock.mode: lockstep       # the sim is lockstep; said for the record
