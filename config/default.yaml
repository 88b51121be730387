# swarmswitch default scenario (README, "Config"). Every key is optional: a missing key keeps
# this value (the struct defaults in config/scenario.hpp). Override any key on the command line with
# --set KEY=VALUE, e.g. --set arena.area=14 or --set 'robot.proximity_angles_deg=[0,45,90,135,180,225,270,315]'.

seed: 1                       # integer in [0, 2^64-1]; every random draw of the run derives from it

clock:
  mode: lockstep              # lockstep | realtime (README, "Time")
  tick: 0.1                   # s of sim time per tick, in (0, 1]; ARGoS experiments of the lab
  duration: 300.0             # s of sim time the run lasts, in (0, 1e6]; swarmswitch default (the fire is out by then in most runs)
  dead_robot_timeout: 10.0    # wall s without an acknowledgement before a robot is dead, in (0, 3600]; swarmswitch default
  startup_timeout: 60.0       # wall s the world waits for every node to come up (and a node for the world), in (0, 3600]; swarmswitch default
  drift: false                # true: no shared clock; each robot reads its own, with a seeded offset and rate error
                              # (block timestamps, the trigger); the world and the metrics keep world time (issue 14)
  max_offset: 0.5             # s, in [0, 3600]: each robot's clock offset, uniform in ±this (clock.drift)
  max_rate_error: 100.0       # ppm, in [0, 1e5]: each robot's clock rate error, uniform in ±this (clock.drift)

arena:
  area: 7.0                   # m², square, in (0, 10000]; paper, Table 1 (7, 14 or 28)

swarm:
  density: 3.0                # robots per m², >= 0; paper, Table 1 (1-6)
  # robots: N                 # number of robots, in [1, 1000]. Left out on purpose: when not given
  #                           # (here or with --set swarm.robots=N), N = round(arena.area × swarm.density),
  #                           # here round(7 × 3) = 21. When given, it wins over the density.

robot:                        # the e-puck
  body_radius: 0.035          # m; ARGoS e-puck model
  wheel_base: 0.053           # m, distance between the wheels, <= 2 × body_radius; ARGoS e-puck model
  cruise_speed: 0.10          # m/s, <= max_wheel_speed; the lab's controllers
  max_wheel_speed: 0.129      # m/s; e-puck motor limit (the world clamps commands to it)
  proximity_range: 0.10       # m; ARGoS e-puck model
  proximity_angles_deg: [17, 50, 90, 150, 210, 270, 310, 343]   # degrees, 8 in [0, 360), around the body; ARGoS e-puck model
  ground_sensors: [[0.03, -0.009], [0.03, 0.0], [0.03, 0.009]]   # m, 3 [x, y] in the robot frame (x forward, y left); ARGoS e-puck model

random_walk:
  mean_leg: 4.0               # s, mean of the exponential straight-leg length; the lab's controllers
  max_turn: 0.8               # s, turns last uniform [0, max_turn]; the lab's controllers
  avoid_threshold: 0.1        # proximity reading in (0, 1) above which a robot turns away; swarmswitch default

comm:
  range: 0.40                 # m; paper, Table 1
  line_of_sight: true         # true | false: other robots' bodies block a link; paper, Table 1
  profile: geth               # the network between linked robots: a file of config/comm/ (ideal | geth | radio),
                              # which gives setup_delay, latency, jitter, bandwidth, queue and loss; any of those
                              # keys set here or with --set wins over the profile's. geth reproduces the paper
                              # (docs/network.md)

fire:
  diameter: 0.60              # m, of the black patch, < arena side; paper, Table 1
  shot_window: 0.0            # s in [0, 10]: glbs.r_est robots at the patch putting their water on within this long
                              # of one another put the fire out; 0: in one tick, the paper's synchronous shot

chain:
  period: 2.0                 # s of sim time between blocks (Clique period); the lab's default
  seal_until: 0.0             # s of sim time after which nobody seals, >= 0 (0: until the end); swarmswitch default

glbs:
  r_est: 4                    # robots needed to put the fire out, >= 1; paper, Table 1
  delta_r_sync: 2             # extra robots in R_sync, >= 0; paper, Table 1
  delta_r_async: 1            # extra robots in R_async, >= 0; paper, Table 1
  imposed_delay: 10.0         # Δt, s, >= 0; paper, Table 1 (2.0-30.0 in steps of 0.1); or auto: R_sync's arrivals
                              # propose it from the chain lags each robot saw (docs/delta-t.md; needs ready_on: state)
  delay_bounds: [2.0, 120.0]  # s: the least and the largest Δt that auto may choose, whatever R_sync proposes
  witnesses: 1                # robots whose own sensing a claim needs, >= 1: a fire counts once this many reported
                              # it, an arrival only with witnesses - 1 neighbours' signed range-and-bearing
                              # attestations; 1 is the paper's protocol, 2 the defence against lies (issue 13)
  trigger: paper               # when an extinguisher shoots (docs/triggers.md): paper (the ready block's timestamp
                              # + imposed_delay on the robot's clock), chain_paced (its head trigger_blocks past the
                              # ready block) or local (a countdown agreed at the fire over the links)
  trigger_blocks: 1           # chain_paced: blocks past the ready block, >= 1
  ready_on: state             # what an extinguisher waits on through a reorg (docs/triggers.md "Ready on"): state
                              # (the ready decision whatever block carries it, Δt from R_sync's last arrival; the
                              # r_est lowest addresses of R_sync shoot; chosen from docs/results/ready-state) or
                              # block (the head's ready block, Δt from its timestamp; the paper's)

dds:
  domain: auto                # DDS domain id in [0, 232] (Fast DDS default ports), or auto: one per run
  profile: default            # transports: config/dds/NAME.xml; default (shared memory + UDP) or udp (captures)
  statistics: false           # Fast DDS statistics topics, for Fast DDS Monitor
  security: off               # on: DDS Security, every participant authenticated, access-controlled and
                              # encrypting with the run's certificates (launch/security.sh, docs/security.md)
  discovery: simple           # simple: every participant announces itself to every other; server: to the
                              # world's participant, the run's discovery server (issue 25)
  chain: peers                # how chain messages travel: peers (swarm/chain, node to node) or world (inside
                              # actuations and sensors, relayed by the world; lockstep only; issue 25)

byzantine: []                 # robots with a faulty mind: [{robot: K, kind: NAME}, ...]; NAME is forged_seal,
                              # out_of_turn, spam, withhold, equivocate, false_fire or false_arrival (issue 13)
