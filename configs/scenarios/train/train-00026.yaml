format: fisra-scenario/1
name: train-00026
description: 'generated: crossing, cooperative, conflict'
duration_s: 98.3
aircraft:
- id: uav1
  start:
    north_m: -1065.24
    east_m: 184.2
    alt_m: 145.26
    airspeed_mps: 24.75
    heading_deg: 350.189
  target:
    north_m: 1179.84
    east_m: -204.02
    alt_m: 145.26
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 603.06
    east_m: 997.4
    alt_m: 141.28
    airspeed_mps: 28.438
    heading_deg: 240.176
  target:
    north_m: -535.0
    east_m: -987.85
    alt_m: 141.28
  sensors:
  - radar
  - adsb
