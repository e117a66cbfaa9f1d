format: fisra-scenario/1
name: train-00015
description: 'generated: head-on, radar+adsb vs dark, symmetric conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: 528.12
    east_m: -943.01
    alt_m: 239.35
    airspeed_mps: 20.134
    heading_deg: 119.25
  target:
    north_m: -794.97
    east_m: 1419.5
    alt_m: 239.35
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1173.66
    east_m: 2095.68
    alt_m: 239.35
    airspeed_mps: 44.87
    heading_deg: 299.25
  target:
    north_m: 794.97
    east_m: -1419.5
    alt_m: 239.35
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
