format: fisra-scenario/1
name: train-00001
description: 'generated: crossing, cooperative, symmetric conflict'
duration_s: 91.6
aircraft:
- id: uav1
  start:
    north_m: 1177.15
    east_m: -143.17
    alt_m: 240.06
    airspeed_mps: 29.54
    heading_deg: 173.065
  target:
    north_m: -1712.17
    east_m: 208.25
    alt_m: 240.06
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -260.83
    east_m: -1156.79
    alt_m: 240.06
    airspeed_mps: 29.54
    heading_deg: 77.294
  target:
    north_m: 379.38
    east_m: 1682.55
    alt_m: 240.06
  sensors:
  - radar
  - adsb
