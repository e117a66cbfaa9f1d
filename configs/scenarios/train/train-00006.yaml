format: fisra-scenario/1
name: train-00006
description: 'generated: crossing, cooperative, conflict'
duration_s: 94.5
aircraft:
- id: uav1
  start:
    north_m: 777.98
    east_m: -856.93
    alt_m: 236.05
    airspeed_mps: 27.723
    heading_deg: 132.235
  target:
    north_m: -1037.62
    east_m: 1142.92
    alt_m: 236.05
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -844.7
    east_m: -302.87
    alt_m: 232.61
    airspeed_mps: 22.102
    heading_deg: 23.736
  target:
    north_m: 1112.94
    east_m: 557.95
    alt_m: 232.61
  sensors:
  - radar
  - adsb
