kind: sweep
name: fuzz/grid
scenario: ../scenarios/furniture/two_chairs_swap.yaml
seeds: 3
ci_seeds: 1
grid:
  control.params.linear_speed_mps: [0.1, 0.2]
  criteria[0].threshold: [0.5]
  camera.depth_noise: [tof, none]
objectives:
  - {metric: time_to_goal_s, better: lower}
