format: fisra-scenario/1
name: val-00067
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 88.9
aircraft:
- id: uav1
  start:
    north_m: 876.19
    east_m: -500.41
    alt_m: 251.56
    airspeed_mps: 26.322
    heading_deg: 150.29
  target:
    north_m: -1315.93
    east_m: 750.44
    alt_m: 251.56
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 541.58
    east_m: 1799.4
    alt_m: 270.39
    airspeed_mps: 49.595
    heading_deg: 253.247
  target:
    north_m: -453.13
    east_m: -1504.97
    alt_m: 270.39
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -774.37
    east_m: 249.65
    alt_m: 270.51
    airspeed_mps: 19.57
    heading_deg: 342.162
  target:
    north_m: 1775.11
    east_m: -570.75
    alt_m: 270.51
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -308.56
    east_m: -783.88
    alt_m: 257.26
    airspeed_mps: 22.0
    heading_deg: 68.51
  target:
    north_m: 393.93
    east_m: 1000.43
    alt_m: 257.26
  sensors:
  - radar
  - adsb
