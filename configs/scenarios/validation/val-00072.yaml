format: fisra-scenario/1
name: val-00072
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: -843.97
    east_m: 463.94
    alt_m: 190.03
    airspeed_mps: 21.307
    heading_deg: 331.202
  target:
    north_m: 1694.98
    east_m: -931.75
    alt_m: 190.03
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1636.28
    east_m: 1337.1
    alt_m: 185.84
    airspeed_mps: 50.035
    heading_deg: 322.716
  target:
    north_m: 1567.28
    east_m: -1101.99
    alt_m: 185.84
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
