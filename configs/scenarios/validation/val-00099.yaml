format: fisra-scenario/1
name: val-00099
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 85.9
aircraft:
- id: uav1
  start:
    north_m: -666.51
    east_m: -415.45
    alt_m: 216.98
    airspeed_mps: 20.275
    heading_deg: 31.936
  target:
    north_m: 1534.59
    east_m: 956.53
    alt_m: 216.98
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 717.02
    east_m: 330.85
    alt_m: 239.89
    airspeed_mps: 21.686
    heading_deg: 210.611
  target:
    north_m: -828.96
    east_m: -583.83
    alt_m: 239.89
  sensors:
  - radar
  - adsb
  avoidance: false
