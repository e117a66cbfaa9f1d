format: fisra-scenario/1
name: val-00055
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: 257.88
    east_m: -964.38
    alt_m: 257.92
    airspeed_mps: 24.177
    heading_deg: 103.173
  target:
    north_m: -222.89
    east_m: 1089.75
    alt_m: 257.92
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 899.31
    east_m: 97.63
    alt_m: 268.06
    airspeed_mps: 22.319
    heading_deg: 186.535
  target:
    north_m: -1058.6
    east_m: -126.65
    alt_m: 268.06
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -317.41
    east_m: 1928.2
    alt_m: 272.25
    airspeed_mps: 40.472
    heading_deg: 279.23
  target:
    north_m: 271.71
    east_m: -1697.2
    alt_m: 272.25
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -1094.25
    east_m: -504.55
    alt_m: 261.09
    airspeed_mps: 27.428
    heading_deg: 25.074
  target:
    north_m: 1487.01
    east_m: 703.16
    alt_m: 261.09
  sensors:
  - radar
