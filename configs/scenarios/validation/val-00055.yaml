format: fisra-scenario/1
name: val-00055
description: 'generated: head-on, cooperative, conflict'
duration_s: 92.5
aircraft:
- id: uav1
  start:
    north_m: 390.07
    east_m: 1169.44
    alt_m: 141.15
    airspeed_mps: 29.78
    heading_deg: 251.554
  target:
    north_m: -608.97
    east_m: -1825.73
    alt_m: 141.15
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -428.28
    east_m: -945.33
    alt_m: 137.65
    airspeed_mps: 26.675
    heading_deg: 71.779
  target:
    north_m: 243.43
    east_m: 1095.16
    alt_m: 137.65
  sensors:
  - radar
  - adsb
