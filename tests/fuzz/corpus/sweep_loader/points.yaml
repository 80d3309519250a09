kind: sweep
name: fuzz/points
scenario: ../scenarios/furniture/track_occluded_chair.yaml
points:
  - {duration_s: 5, robots[0].goal.x: 0.5}
  - {duration_s: 6, robots[0].goal.x: [1, 2]}
