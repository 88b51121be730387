# swarmswitch effective scenario config: every key, swarm.robots explicit.
seed: 1
clock:
  mode: lockstep
  tick: 0.1
  duration: 300.0
  dead_robot_timeout: 10.0
  startup_timeout: 60.0
arena:
  area: 7.0
swarm:
  density: 3.0
  robots: 21
robot:
  body_radius: 0.035
  wheel_base: 0.053
  cruise_speed: 0.1
  max_wheel_speed: 0.129
  proximity_range: 0.1
  proximity_angles_deg: [17.0, 50.0, 90.0, 150.0, 210.0, 270.0, 310.0, 343.0]
  ground_sensors: [[0.03, -0.009], [0.03, 0.0], [0.03, 0.009]]
random_walk:
  mean_leg: 4.0
  max_turn: 0.8
  avoid_threshold: 0.1
comm:
  range: 0.4
  line_of_sight: true
  profile: geth
  setup_delay: 1.0
  latency: 0.25
  jitter: 0.5
  bandwidth: 0.0
  queue: 65536.0
  loss: 0.0
fire:
  diameter: 0.6
chain:
  period: 2.0
  seal_until: 0.0
glbs:
  r_est: 4
  delta_r_sync: 2
  delta_r_async: 1
  imposed_delay: 10.0
dds:
  domain: auto
