format: fisra-scenario/1
name: val-00054
description: 'generated: converging, radar-only, conflict'
duration_s: 91.0
aircraft:
- id: uav1
  start:
    north_m: -722.13
    east_m: 639.82
    alt_m: 281.3
    airspeed_mps: 24.267
    heading_deg: 320.164
  target:
    north_m: 1063.04
    east_m: -849.41
    alt_m: 281.3
  sensors:
  - radar
- id: uav2
  start:
    north_m: 17.59
    east_m: -901.03
    alt_m: 269.7
    airspeed_mps: 21.236
    heading_deg: 91.471
  target:
    north_m: -51.12
    east_m: 1774.4
    alt_m: 269.7
  sensors:
  - radar
- id: uav3
  start:
    north_m: 1037.23
    east_m: 362.32
    alt_m: 270.55
    airspeed_mps: 29.833
    heading_deg: 199.269
  target:
    north_m: -1048.31
    east_m: -366.76
    alt_m: 270.55
  sensors:
  - radar
