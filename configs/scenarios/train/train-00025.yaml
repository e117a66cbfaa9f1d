format: fisra-scenario/1
name: train-00025
description: 'generated: overtaking, cooperative, conflict'
duration_s: 90.2
aircraft:
- id: uav1
  start:
    north_m: 794.27
    east_m: 255.23
    alt_m: 278.67
    airspeed_mps: 19.76
    heading_deg: 197.814
  target:
    north_m: -1626.35
    east_m: -522.61
    alt_m: 278.67
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1117.18
    east_m: 364.96
    alt_m: 297.07
    airspeed_mps: 29.802
    heading_deg: 201.349
  target:
    north_m: -1142.06
    east_m: -518.1
    alt_m: 297.07
  sensors:
  - radar
  - adsb
