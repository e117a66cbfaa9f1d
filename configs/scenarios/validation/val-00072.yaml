format: fisra-scenario/1
name: val-00072
description: 'generated: converging, cooperative, conflict'
duration_s: 107.2
aircraft:
- id: uav1
  start:
    north_m: 931.21
    east_m: -547.74
    alt_m: 172.58
    airspeed_mps: 19.711
    heading_deg: 149.076
  target:
    north_m: -1077.75
    east_m: 655.74
    alt_m: 172.58
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 406.28
    east_m: 1286.9
    alt_m: 169.56
    airspeed_mps: 28.422
    heading_deg: 252.433
  target:
    north_m: -379.21
    east_m: -1194.15
    alt_m: 169.56
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -1315.5
    east_m: 344.96
    alt_m: 180.14
    airspeed_mps: 26.728
    heading_deg: 345.815
  target:
    north_m: 1675.08
    east_m: -410.92
    alt_m: 180.14
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -473.4
    east_m: -1216.81
    alt_m: 161.99
    airspeed_mps: 26.81
    heading_deg: 68.779
  target:
    north_m: 396.62
    east_m: 1023.76
    alt_m: 161.99
  sensors:
  - radar
  - adsb
