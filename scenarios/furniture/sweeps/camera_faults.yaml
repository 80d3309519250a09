# Which camera fault moves which tracking metric (issue 13 item 3): track_occluded_chair with one fault at a time at
# two levels, beside the fault-free run; 3 seeds a setting (CI form: 1). sweep.html plots every metric against the
# fault setting; sweep.json's `best` and each point's `fault_*` metrics say what was injected.
kind: sweep
name: furniture/camera_faults
description: >-
  track_occluded_chair under dropped frames, latency jitter, depth holes and detector outages, one at a time.
scenario: ../track_occluded_chair.yaml
grid:
  faults:
    - {}
    - {frame_drop_rate: 0.2}
    - {frame_drop_rate: 0.5}
    - {latency_jitter_s: 0.1}
    - {latency_jitter_s: 0.3}
    - {depth_holes: {fraction: 0.05, blob_px: 12}}
    - {depth_holes: {fraction: 0.2, blob_px: 24}}
    - {detector_outage: {rate_per_min: 4, duration_s: 1.0}}
    - {detector_outage: {rate_per_min: 8, duration_s: 2.0}}
