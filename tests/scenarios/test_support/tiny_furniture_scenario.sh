# Sourced by the CLI tests: a tiny valid furniture scenario (1 s, a 64 x 48 camera, one omnibot carrying a chair
# 0.5 m from its goal, so no seed succeeds in time) that each test breaks or reruns in its own way. Needs $repo.
#   tiny_furniture_scenario NAME SCENE SEEDS SUCCESS_RATE_THRESHOLD
tiny_furniture_scenario() {
  cat <<EOF_YAML
kind: furniture
name: $1
scene: $2
models_dir: $repo/models
duration_s: 1
seeds: $3
camera: {name: kinect, width: 64, height: 48}
control: {controller: translate_then_rotate}
robots:
  - name: bot
    model: omnibot
    carries: {name: chair, model: chair}
    start: {x: 0, y: 0, yaw_deg: 0}
    goal: {x: 0.5, y: 0, yaw_deg: 0}
criteria:
  - {metric: success_rate, op: ">=", threshold: $4}
EOF_YAML
}
