format: fisra-scenario/1
name: val-00088
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: -386.11
    east_m: -786.31
    alt_m: 130.89
    airspeed_mps: 20.175
    heading_deg: 63.847
  target:
    north_m: 666.52
    east_m: 1357.39
    alt_m: 130.89
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -467.64
    east_m: -1248.56
    alt_m: 122.85
    airspeed_mps: 34.0
    heading_deg: 71.027
  target:
    north_m: 283.18
    east_m: 935.32
    alt_m: 122.85
  sensors:
  - radar
  - adsb
  avoidance: false
