# Which camera fault moves which door-approach metric (issue 13 item 3): approach_door with one fault at a time at two
# levels, beside the fault-free run (its own 10 seeds; CI form: 3). Latency jitter delays the map's observations;
# the approach controller follows the mapped door, so it shows in the approach errors.
kind: sweep
name: wheelchair/camera_faults
description: >-
  approach_door under dropped frames, latency jitter, depth holes and detector outages, one at a time.
scenario: ../approach_door.yaml
grid:
  faults:
    - {}
    - {frame_drop_rate: 0.2}
    - {frame_drop_rate: 0.5}
    - {latency_jitter_s: 0.2}
    - {latency_jitter_s: 0.6}
    - {depth_holes: {fraction: 0.05, blob_px: 12}}
    - {depth_holes: {fraction: 0.2, blob_px: 24}}
    - {detector_outage: {rate_per_min: 4, duration_s: 1.0}}
    - {detector_outage: {rate_per_min: 8, duration_s: 2.0}}
