format: fisra-scenario/1
name: val-00071
description: 'generated: converging, cooperative, conflict'
duration_s: 109.1
aircraft:
- id: uav1
  start:
    north_m: -1401.66
    east_m: -383.12
    alt_m: 199.02
    airspeed_mps: 29.479
    heading_deg: 17.353
  target:
    north_m: 1329.08
    east_m: 470.16
    alt_m: 199.02
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -8.34
    east_m: -1145.14
    alt_m: 183.29
    airspeed_mps: 19.158
    heading_deg: 89.175
  target:
    north_m: 29.78
    east_m: 1503.18
    alt_m: 183.29
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1451.05
    east_m: 21.65
    alt_m: 181.0
    airspeed_mps: 28.928
    heading_deg: 181.731
  target:
    north_m: -1462.81
    east_m: -66.39
    alt_m: 181.0
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -41.56
    east_m: 1324.11
    alt_m: 199.97
    airspeed_mps: 26.557
    heading_deg: 271.602
  target:
    north_m: 22.76
    east_m: -975.48
    alt_m: 199.97
  sensors:
  - radar
  - adsb
