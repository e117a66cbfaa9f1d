format: fisra-scenario/1
name: train-00039
description: 'generated: overtaking, cooperative, conflict'
duration_s: 106.2
aircraft:
- id: uav1
  start:
    north_m: 445.92
    east_m: -952.41
    alt_m: 233.88
    airspeed_mps: 18.649
    heading_deg: 115.089
  target:
    north_m: -753.01
    east_m: 1608.3
    alt_m: 233.88
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 822.72
    east_m: -1245.19
    alt_m: 240.47
    airspeed_mps: 31.908
    heading_deg: 123.522
  target:
    north_m: -675.05
    east_m: 1015.83
    alt_m: 240.47
  sensors:
  - radar
  - adsb
