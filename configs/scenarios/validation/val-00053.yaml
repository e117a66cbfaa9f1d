format: fisra-scenario/1
name: val-00053
description: 'generated: crossing, cooperative, conflict'
duration_s: 92.4
aircraft:
- id: uav1
  start:
    north_m: -1010.31
    east_m: -389.73
    alt_m: 193.83
    airspeed_mps: 28.248
    heading_deg: 21.094
  target:
    north_m: 1074.92
    east_m: 414.65
    alt_m: 193.83
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -746.7
    east_m: -802.32
    alt_m: 199.96
    airspeed_mps: 25.711
    heading_deg: 47.731
  target:
    north_m: 962.67
    east_m: 1078.31
    alt_m: 199.96
  sensors:
  - radar
  - adsb
