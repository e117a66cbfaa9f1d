format: fisra-scenario/1
name: train-00023
description: 'generated: crossing, cooperative, conflict'
duration_s: 91.3
aircraft:
- id: uav1
  start:
    north_m: -665.6
    east_m: 594.16
    alt_m: 136.08
    airspeed_mps: 21.598
    heading_deg: 318.246
  target:
    north_m: 1094.16
    east_m: -976.73
    alt_m: 136.08
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -929.57
    east_m: -609.23
    alt_m: 143.05
    airspeed_mps: 27.767
    heading_deg: 35.084
  target:
    north_m: 984.81
    east_m: 735.41
    alt_m: 143.05
  sensors:
  - radar
  - adsb
