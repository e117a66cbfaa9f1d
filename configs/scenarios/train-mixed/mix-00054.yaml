format: fisra-scenario/1
name: mix-00054
description: 'generated: converging, radar vs adsb-out, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: -769.5
    east_m: -489.93
    alt_m: 181.42
    airspeed_mps: 20.22
    heading_deg: 32.077
  target:
    north_m: 953.78
    east_m: 590.1
    alt_m: 181.42
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 2091.69
    east_m: -1053.25
    alt_m: 183.04
    airspeed_mps: 58.471
    heading_deg: 153.467
  target:
    north_m: -1424.15
    east_m: 702.21
    alt_m: 183.04
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -415.99
    east_m: 2053.55
    alt_m: 181.69
    airspeed_mps: 46.918
    heading_deg: 281.271
  target:
    north_m: 276.4
    east_m: -1420.79
    alt_m: 181.69
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
