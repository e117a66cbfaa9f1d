format: fisra-scenario/1
name: val-00092
description: 'generated: converging, radar+adsb vs adsb-out/dark, conflict'
duration_s: 101.9
aircraft:
- id: uav1
  start:
    north_m: 1011.49
    east_m: 158.17
    alt_m: 175.1
    airspeed_mps: 20.798
    heading_deg: 186.396
  target:
    north_m: -1237.71
    east_m: -93.98
    alt_m: 175.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -114.17
    east_m: 2231.32
    alt_m: 188.72
    airspeed_mps: 41.379
    heading_deg: 272.872
  target:
    north_m: 87.64
    east_m: -1791.96
    alt_m: 188.72
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -2350.96
    east_m: -80.99
    alt_m: 189.73
    airspeed_mps: 49.991
    heading_deg: 1.317
  target:
    north_m: 1445.21
    east_m: 6.29
    alt_m: 189.73
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -2.0
    east_m: -2295.55
    alt_m: 187.6
    airspeed_mps: 44.724
    heading_deg: 89.761
  target:
    north_m: 12.28
    east_m: 1126.4
    alt_m: 187.6
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
