format: fisra-scenario/1
name: val-00096
description: 'generated: converging, adsb vs dark, conflict'
duration_s: 102.7
aircraft:
- id: uav1
  start:
    north_m: 729.94
    east_m: 646.0
    alt_m: 186.97
    airspeed_mps: 18.228
    heading_deg: 221.38
  target:
    north_m: -795.11
    east_m: -697.55
    alt_m: 186.97
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -744.18
    east_m: 888.84
    alt_m: 164.5
    airspeed_mps: 23.932
    heading_deg: 309.963
  target:
    north_m: 977.21
    east_m: -1165.33
    alt_m: 164.5
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -2068.45
    east_m: -928.92
    alt_m: 161.33
    airspeed_mps: 42.704
    heading_deg: 24.079
  target:
    north_m: 1808.25
    east_m: 803.5
    alt_m: 161.33
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 539.58
    east_m: -924.53
    alt_m: 161.45
    airspeed_mps: 21.838
    heading_deg: 120.273
  target:
    north_m: -692.12
    east_m: 1185.57
    alt_m: 161.45
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
