format: fisra-scenario/1
name: mix-00029
description: 'generated: converging, radar vs avoids/avoids+adsb-out, conflict'
duration_s: 102.0
aircraft:
- id: uav1
  start:
    north_m: -304.27
    east_m: -1095.11
    alt_m: 197.29
    airspeed_mps: 22.778
    heading_deg: 75.933
  target:
    north_m: 451.52
    east_m: 1921.16
    alt_m: 197.29
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1125.87
    east_m: 232.36
    alt_m: 219.57
    airspeed_mps: 24.485
    heading_deg: 191.33
  target:
    north_m: -1498.52
    east_m: -293.48
    alt_m: 219.57
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav3
  start:
    north_m: -872.24
    east_m: 855.71
    alt_m: 207.39
    airspeed_mps: 26.609
    heading_deg: 316.024
  target:
    north_m: 1097.51
    east_m: -1044.88
    alt_m: 207.39
  sensors:
  - adsb
