# A sweep small enough for a test (tests/scenarios/cli_sweep_test.sh): two_chairs_swap cut to 6 s, at two linear
# speeds and two camera rates, one seed each.
kind: sweep
name: test/tiny_sweep
scenario: ../../../scenarios/furniture/two_chairs_swap.yaml
seeds: 1
grid:
  duration_s: [6]
  control.params.linear_speed_mps: [0.1, 0.3]
  camera.rate_hz: [10, 15]
