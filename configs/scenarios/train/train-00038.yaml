format: fisra-scenario/1
name: train-00038
description: 'generated: overtaking, cooperative, conflict'
duration_s: 99.5
aircraft:
- id: uav1
  start:
    north_m: 824.91
    east_m: 583.02
    alt_m: 250.26
    airspeed_mps: 21.164
    heading_deg: 215.251
  target:
    north_m: -1205.09
    east_m: -851.72
    alt_m: 250.26
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1178.83
    east_m: 809.13
    alt_m: 250.12
    airspeed_mps: 34.0
    heading_deg: 215.509
  target:
    north_m: -1039.12
    east_m: -773.46
    alt_m: 250.12
  sensors:
  - radar
  - adsb
