format: fisra-scenario/1
name: train-00004
description: 'generated: converging, radar vs adsb-out/avoids+adsb-out, conflict'
duration_s: 94.4
aircraft:
- id: uav1
  start:
    north_m: -594.79
    east_m: 647.15
    alt_m: 168.31
    airspeed_mps: 19.271
    heading_deg: 311.327
  target:
    north_m: 1066.5
    east_m: -1242.1
    alt_m: 168.31
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -167.56
    east_m: -990.64
    alt_m: 175.29
    airspeed_mps: 23.175
    heading_deg: 79.912
  target:
    north_m: 338.43
    east_m: 1853.31
    alt_m: 175.29
  sensors:
  - adsb
- id: uav3
  start:
    north_m: 1892.57
    east_m: 922.99
    alt_m: 165.93
    airspeed_mps: 50.873
    heading_deg: 205.681
  target:
    north_m: -1062.52
    east_m: -497.96
    alt_m: 165.93
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
