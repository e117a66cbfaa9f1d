format: fisra-scenario/1
name: val-00000
description: 'generated: crossing, cooperative, conflict'
duration_s: 87.3
aircraft:
- id: uav1
  start:
    north_m: 867.54
    east_m: 313.24
    alt_m: 216.02
    airspeed_mps: 24.747
    heading_deg: 199.853
  target:
    north_m: -1347.49
    east_m: -486.53
    alt_m: 216.02
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -505.2
    east_m: 671.66
    alt_m: 200.41
    airspeed_mps: 19.801
    heading_deg: 311.893
  target:
    north_m: 1135.9
    east_m: -1157.8
    alt_m: 200.41
  sensors:
  - radar
  - adsb
