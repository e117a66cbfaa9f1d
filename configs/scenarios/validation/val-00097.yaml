format: fisra-scenario/1
name: val-00097
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: -1008.76
    east_m: -757.74
    alt_m: 227.74
    airspeed_mps: 25.884
    heading_deg: 37.58
  target:
    north_m: 1014.86
    east_m: 799.52
    alt_m: 227.74
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1015.53
    east_m: -779.99
    alt_m: 242.81
    airspeed_mps: 26.585
    heading_deg: 142.248
  target:
    north_m: -1040.25
    east_m: 811.9
    alt_m: 242.81
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 419.64
    east_m: 2639.45
    alt_m: 223.98
    airspeed_mps: 54.688
    heading_deg: 260.719
  target:
    north_m: -293.03
    east_m: -1721.5
    alt_m: 223.98
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
