format: fisra-scenario/1
name: val-00075
description: 'generated: converging, adsb vs adsb-out, conflict'
duration_s: 105.9
aircraft:
- id: uav1
  start:
    north_m: -1247.07
    east_m: -61.34
    alt_m: 276.39
    airspeed_mps: 26.506
    heading_deg: 0.269
  target:
    north_m: 1058.08
    east_m: -50.53
    alt_m: 276.39
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1022.4
    east_m: -2253.56
    alt_m: 265.29
    airspeed_mps: 46.579
    heading_deg: 114.793
  target:
    north_m: -605.23
    east_m: 1270.04
    alt_m: 265.29
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 926.71
    east_m: 1159.32
    alt_m: 282.1
    airspeed_mps: 29.948
    heading_deg: 230.957
  target:
    north_m: -1077.92
    east_m: -1312.42
    alt_m: 282.1
  sensors:
  - radar
  avoidance: false
