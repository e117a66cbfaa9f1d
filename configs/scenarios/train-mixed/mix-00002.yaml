format: fisra-scenario/1
name: mix-00002
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 88.1
aircraft:
- id: uav1
  start:
    north_m: -798.56
    east_m: -268.19
    alt_m: 216.73
    airspeed_mps: 21.783
    heading_deg: 18.564
  target:
    north_m: 1300.27
    east_m: 436.69
    alt_m: 216.73
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1147.98
    east_m: -504.93
    alt_m: 228.94
    airspeed_mps: 34.0
    heading_deg: 26.912
  target:
    north_m: 1048.45
    east_m: 609.93
    alt_m: 228.94
  sensors:
  - radar
  avoidance: false
