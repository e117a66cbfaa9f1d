format: fisra-scenario/1
name: mix-00110
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 104.0
aircraft:
- id: uav1
  start:
    north_m: -80.57
    east_m: 1411.61
    alt_m: 169.51
    airspeed_mps: 29.012
    heading_deg: 273.267
  target:
    north_m: 104.35
    east_m: -1828.23
    alt_m: 169.51
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 199.84
    east_m: -1119.33
    alt_m: 152.58
    airspeed_mps: 22.226
    heading_deg: 101.673
  target:
    north_m: -406.29
    east_m: 1814.59
    alt_m: 152.58
  sensors:
  - radar
  avoidance: false
