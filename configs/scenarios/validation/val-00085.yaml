format: fisra-scenario/1
name: val-00085
description: 'generated: converging, cooperative, conflict'
duration_s: 91.7
aircraft:
- id: uav1
  start:
    north_m: -69.48
    east_m: -1100.89
    alt_m: 211.02
    airspeed_mps: 27.428
    heading_deg: 89.144
  target:
    north_m: -27.74
    east_m: 1691.57
    alt_m: 211.02
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 790.02
    east_m: -320.2
    alt_m: 221.39
    airspeed_mps: 19.202
    heading_deg: 157.6
  target:
    north_m: -1047.1
    east_m: 437.0
    alt_m: 221.39
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 114.5
    east_m: 1056.63
    alt_m: 204.21
    airspeed_mps: 25.214
    heading_deg: 261.345
  target:
    north_m: -342.74
    east_m: -1947.23
    alt_m: 204.21
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -793.66
    east_m: 42.78
    alt_m: 213.45
    airspeed_mps: 19.302
    heading_deg: 356.366
  target:
    north_m: 2006.76
    east_m: -135.06
    alt_m: 213.45
  sensors:
  - radar
  - adsb
