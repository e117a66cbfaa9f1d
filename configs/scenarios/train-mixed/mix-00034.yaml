format: fisra-scenario/1
name: mix-00034
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 94.7
aircraft:
- id: uav1
  start:
    north_m: -1053.18
    east_m: 584.75
    alt_m: 265.27
    airspeed_mps: 28.635
    heading_deg: 330.943
  target:
    north_m: 1430.03
    east_m: -794.91
    alt_m: 265.27
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -232.2
    east_m: -960.5
    alt_m: 269.16
    airspeed_mps: 24.166
    heading_deg: 76.403
  target:
    north_m: 243.36
    east_m: 1005.67
    alt_m: 269.16
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1001.97
    east_m: -267.64
    alt_m: 242.99
    airspeed_mps: 24.035
    heading_deg: 165.135
  target:
    north_m: -1555.47
    east_m: 411.19
    alt_m: 242.99
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 555.94
    east_m: 1059.44
    alt_m: 263.25
    airspeed_mps: 29.077
    heading_deg: 242.307
  target:
    north_m: -673.19
    east_m: -1282.46
    alt_m: 263.25
  sensors:
  - radar
  - adsb
  avoidance: false
