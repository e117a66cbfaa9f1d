format: fisra-scenario/1
name: val-00064
description: 'generated: vertical, radar+adsb vs avoids, conflict'
duration_s: 99.6
aircraft:
- id: uav1
  start:
    north_m: -1150.78
    east_m: 88.94
    alt_m: 186.07
    airspeed_mps: 26.269
    heading_deg: 355.581
  target:
    north_m: 1229.22
    east_m: -95.0
    alt_m: 186.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 750.26
    east_m: 646.53
    alt_m: 60.0
    airspeed_mps: 21.679
    heading_deg: 224.408
  target:
    north_m: -900.83
    east_m: -970.82
    alt_m: 285.06
  climb_max_mps: 2.475
  sensors:
  - radar
  - adsb
  adsb_out: false
