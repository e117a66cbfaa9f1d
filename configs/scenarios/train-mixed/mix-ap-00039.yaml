format: fisra-scenario/1
name: mix-ap-00039
description: 'generated: converging, radar+adsb vs adsb-out/dark, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: -900.99
    east_m: -965.42
    alt_m: 249.65
    airspeed_mps: 27.321
    heading_deg: 46.866
  target:
    north_m: 908.96
    east_m: 966.41
    alt_m: 249.65
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 584.15
    east_m: -1046.44
    alt_m: 248.23
    airspeed_mps: 22.958
    heading_deg: 119.174
  target:
    north_m: -845.77
    east_m: 1514.83
    alt_m: 248.23
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 1030.76
    east_m: 783.61
    alt_m: 270.36
    airspeed_mps: 24.843
    heading_deg: 217.173
  target:
    north_m: -1553.98
    east_m: -1176.36
    alt_m: 270.36
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -1195.79
    east_m: 2331.97
    alt_m: 263.74
    airspeed_mps: 55.378
    heading_deg: 297.159
  target:
    north_m: 534.17
    east_m: -1040.04
    alt_m: 263.74
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
