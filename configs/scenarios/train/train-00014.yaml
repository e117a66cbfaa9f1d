format: fisra-scenario/1
name: train-00014
description: 'generated: crossing, cooperative, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: -57.38
    east_m: -1007.32
    alt_m: 162.29
    airspeed_mps: 25.278
    heading_deg: 86.74
  target:
    north_m: 81.29
    east_m: 1427.15
    alt_m: 162.29
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -716.05
    east_m: 355.44
    alt_m: 142.18
    airspeed_mps: 18.409
    heading_deg: 335.646
  target:
    north_m: 1564.84
    east_m: -677.02
    alt_m: 142.18
  sensors:
  - radar
  - adsb
