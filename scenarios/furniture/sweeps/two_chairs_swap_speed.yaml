# Tuning the furniture controller (issue 12 item 1): two_chairs_swap at three linear speeds of the
# translate-then-rotate controller, 10 seeds each (CI form: 2). `testbed sweep` runs it; `testbed suite` leaves it out.
kind: sweep
name: furniture/two_chairs_swap_speed
description: >-
  two_chairs_swap with the translate-then-rotate controller's linear speed at 0.10, 0.15 (the scenario's) and
  0.25 m/s: success and steady-state errors against speed, with 95 % intervals over 10 seeds.
scenario: ../two_chairs_swap.yaml
seeds: 10
ci_seeds: 2
grid:
  control.params.linear_speed_mps: [0.10, 0.15, 0.25]
objectives:
  - {metric: time_to_goal_s, better: lower}
