format: fisra-scenario/1
name: mix-00004
description: 'generated: converging, radar vs avoids+adsb-out/dark, conflict'
duration_s: 103.2
aircraft:
- id: uav1
  start:
    north_m: 517.19
    east_m: -1058.14
    alt_m: 237.43
    airspeed_mps: 24.412
    heading_deg: 116.746
  target:
    north_m: -671.5
    east_m: 1300.6
    alt_m: 237.43
  sensors:
  - radar
- id: uav2
  start:
    north_m: 911.51
    east_m: 495.38
    alt_m: 234.73
    airspeed_mps: 20.176
    heading_deg: 208.561
  target:
    north_m: -1581.96
    east_m: -861.89
    alt_m: 234.73
  sensors:
  - radar
- id: uav3
  start:
    north_m: -603.61
    east_m: 1074.28
    alt_m: 252.45
    airspeed_mps: 25.772
    heading_deg: 299.129
  target:
    north_m: 738.36
    east_m: -1333.85
    alt_m: 252.45
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -1164.86
    east_m: -581.2
    alt_m: 251.79
    airspeed_mps: 26.5
    heading_deg: 26.473
  target:
    north_m: 1574.55
    east_m: 783.03
    alt_m: 251.79
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
