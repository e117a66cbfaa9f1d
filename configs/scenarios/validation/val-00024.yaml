format: fisra-scenario/1
name: val-00024
description: 'generated: converging, cooperative, conflict'
duration_s: 105.1
aircraft:
- id: uav1
  start:
    north_m: -806.75
    east_m: 678.9
    alt_m: 259.91
    airspeed_mps: 20.342
    heading_deg: 320.626
  target:
    north_m: 792.67
    east_m: -633.65
    alt_m: 259.91
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -133.04
    east_m: -1215.06
    alt_m: 264.71
    airspeed_mps: 24.991
    heading_deg: 84.545
  target:
    north_m: 95.56
    east_m: 1178.7
    alt_m: 264.71
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1099.87
    east_m: 344.24
    alt_m: 285.49
    airspeed_mps: 20.942
    heading_deg: 196.283
  target:
    north_m: -1807.21
    east_m: -504.89
    alt_m: 285.49
  sensors:
  - radar
  - adsb
