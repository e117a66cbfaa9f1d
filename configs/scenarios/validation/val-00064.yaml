format: fisra-scenario/1
name: val-00064
description: 'generated: overtaking, cooperative, conflict'
duration_s: 86.4
aircraft:
- id: uav1
  start:
    north_m: -679.86
    east_m: 426.17
    alt_m: 181.65
    airspeed_mps: 20.557
    heading_deg: 327.919
  target:
    north_m: 1553.79
    east_m: -973.99
    alt_m: 181.65
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1099.29
    east_m: 634.64
    alt_m: 173.9
    airspeed_mps: 34.0
    heading_deg: 333.823
  target:
    north_m: 1757.63
    east_m: -769.74
    alt_m: 173.9
  sensors:
  - radar
  - adsb
