format: fisra-scenario/1
name: val-00040
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 93.6
aircraft:
- id: uav1
  start:
    north_m: -783.12
    east_m: -724.07
    alt_m: 176.74
    airspeed_mps: 24.807
    heading_deg: 42.422
  target:
    north_m: 1350.39
    east_m: 1225.62
    alt_m: 176.74
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 858.56
    east_m: -528.21
    alt_m: 182.91
    airspeed_mps: 24.338
    heading_deg: 147.753
  target:
    north_m: -1405.19
    east_m: 899.92
    alt_m: 182.91
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -46.63
    east_m: 1886.8
    alt_m: 175.42
    airspeed_mps: 40.967
    heading_deg: 271.966
  target:
    north_m: 83.72
    east_m: -1910.47
    alt_m: 175.42
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
