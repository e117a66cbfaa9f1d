format: fisra-scenario/1
name: train-00017
description: 'generated: overtaking, radar vs avoids, conflict'
duration_s: 90.1
aircraft:
- id: uav1
  start:
    north_m: 607.11
    east_m: 588.52
    alt_m: 176.54
    airspeed_mps: 20.765
    heading_deg: 224.109
  target:
    north_m: -974.68
    east_m: -944.83
    alt_m: 176.54
  sensors:
  - radar
- id: uav2
  start:
    north_m: 859.25
    east_m: 1048.28
    alt_m: 172.92
    airspeed_mps: 34.0
    heading_deg: 233.184
  target:
    north_m: -1101.98
    east_m: -1571.82
    alt_m: 172.92
  sensors:
  - radar
  - adsb
  adsb_out: false
