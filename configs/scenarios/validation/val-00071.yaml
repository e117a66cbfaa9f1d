format: fisra-scenario/1
name: val-00071
description: 'generated: converging, adsb vs adsb-out, conflict'
duration_s: 88.5
aircraft:
- id: uav1
  start:
    north_m: -742.07
    east_m: -565.13
    alt_m: 243.71
    airspeed_mps: 24.048
    heading_deg: 36.97
  target:
    north_m: 1258.46
    east_m: 940.76
    alt_m: 243.71
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 1858.82
    east_m: -688.92
    alt_m: 267.22
    airspeed_mps: 53.778
    heading_deg: 160.278
  target:
    north_m: -1540.33
    east_m: 529.62
    alt_m: 267.22
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -40.82
    east_m: 1773.98
    alt_m: 258.46
    airspeed_mps: 43.94
    heading_deg: 271.326
  target:
    north_m: 38.63
    east_m: -1658.86
    alt_m: 258.46
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
