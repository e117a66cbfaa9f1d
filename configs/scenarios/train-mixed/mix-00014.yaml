format: fisra-scenario/1
name: mix-00014
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 94.6
aircraft:
- id: uav1
  start:
    north_m: 1061.01
    east_m: -574.59
    alt_m: 175.37
    airspeed_mps: 28.548
    heading_deg: 152.007
  target:
    north_m: -1502.15
    east_m: 787.88
    alt_m: 175.37
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 21.23
    east_m: 969.66
    alt_m: 198.59
    airspeed_mps: 23.545
    heading_deg: 268.181
  target:
    north_m: -50.81
    east_m: -1298.76
    alt_m: 198.59
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -851.68
    east_m: -733.2
    alt_m: 200.79
    airspeed_mps: 29.555
    heading_deg: 41.281
  target:
    north_m: 825.23
    east_m: 739.0
    alt_m: 200.79
  sensors:
  - radar
