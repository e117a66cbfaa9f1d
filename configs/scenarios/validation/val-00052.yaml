format: fisra-scenario/1
name: val-00052
description: 'generated: crossing, cooperative, conflict'
duration_s: 108.2
aircraft:
- id: uav1
  start:
    north_m: 1082.93
    east_m: -125.42
    alt_m: 188.78
    airspeed_mps: 19.393
    heading_deg: 173.394
  target:
    north_m: -1328.68
    east_m: 153.88
    alt_m: 188.78
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1056.67
    east_m: 829.76
    alt_m: 189.35
    airspeed_mps: 26.892
    heading_deg: 322.84
  target:
    north_m: 1092.9
    east_m: -799.48
    alt_m: 189.35
  sensors:
  - radar
  - adsb
