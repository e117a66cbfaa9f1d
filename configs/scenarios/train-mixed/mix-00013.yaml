format: fisra-scenario/1
name: mix-00013
description: 'generated: vertical, radar+adsb vs avoids, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: -1150.27
    east_m: -495.08
    alt_m: 142.11
    airspeed_mps: 29.993
    heading_deg: 23.287
  target:
    north_m: 1494.76
    east_m: 643.36
    alt_m: 142.11
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -439.55
    east_m: 671.48
    alt_m: 60.0
    airspeed_mps: 19.433
    heading_deg: 307.094
  target:
    north_m: 851.95
    east_m: -1036.57
    alt_m: 215.4
  climb_max_mps: 1.832
  sensors:
  - radar
  - adsb
  adsb_out: false
