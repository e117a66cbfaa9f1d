format: fisra-scenario/1
name: val-00003
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 100.5
aircraft:
- id: uav1
  start:
    north_m: -889.85
    east_m: -502.52
    alt_m: 214.59
    airspeed_mps: 20.72
    heading_deg: 29.496
  target:
    north_m: 1469.79
    east_m: 832.26
    alt_m: 214.59
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 657.46
    east_m: -1235.24
    alt_m: 194.53
    airspeed_mps: 29.126
    heading_deg: 118.071
  target:
    north_m: -816.51
    east_m: 1528.66
    alt_m: 194.53
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1172.3
    east_m: 304.95
    alt_m: 185.94
    airspeed_mps: 27.93
    heading_deg: 195.643
  target:
    north_m: -1058.92
    east_m: -319.82
    alt_m: 185.94
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -317.35
    east_m: 1026.8
    alt_m: 199.02
    airspeed_mps: 21.821
    heading_deg: 286.666
  target:
    north_m: 276.4
    east_m: -956.57
    alt_m: 199.02
  sensors:
  - radar
  - adsb
