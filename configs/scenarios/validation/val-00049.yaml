format: fisra-scenario/1
name: val-00049
description: 'generated: converging, radar vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: 599.05
    east_m: 569.17
    alt_m: 175.19
    airspeed_mps: 18.057
    heading_deg: 226.831
  target:
    north_m: -1230.67
    east_m: -1381.43
    alt_m: 175.19
  sensors:
  - radar
- id: uav2
  start:
    north_m: -550.74
    east_m: 811.75
    alt_m: 178.47
    airspeed_mps: 26.207
    heading_deg: 304.389
  target:
    north_m: 631.18
    east_m: -915.1
    alt_m: 178.47
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -1511.4
    east_m: -1127.29
    alt_m: 177.19
    airspeed_mps: 41.365
    heading_deg: 37.956
  target:
    north_m: 1111.62
    east_m: 918.77
    alt_m: 177.19
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 643.88
    east_m: -614.49
    alt_m: 166.57
    airspeed_mps: 19.006
    heading_deg: 136.561
  target:
    north_m: -1340.9
    east_m: 1264.97
    alt_m: 166.57
  sensors:
  - radar
  - adsb
