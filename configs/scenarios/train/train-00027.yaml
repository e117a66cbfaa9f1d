format: fisra-scenario/1
name: train-00027
description: 'generated: overtaking, radar+adsb vs dark, symmetric conflict'
duration_s: 102.2
aircraft:
- id: uav1
  start:
    north_m: 83.7
    east_m: 993.57
    alt_m: 154.94
    airspeed_mps: 18.905
    heading_deg: 265.185
  target:
    north_m: -148.6
    east_m: -1763.96
    alt_m: 154.94
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -155.76
    east_m: 2251.26
    alt_m: 154.94
    airspeed_mps: 43.253
    heading_deg: 273.958
  target:
    north_m: 122.18
    east_m: -1765.99
    alt_m: 154.94
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
