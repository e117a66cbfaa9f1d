format: fisra-scenario/1
name: val-00076
description: 'generated: head-on, cooperative, conflict'
duration_s: 98.6
aircraft:
- id: uav1
  start:
    north_m: 811.68
    east_m: -510.63
    alt_m: 139.1
    airspeed_mps: 19.365
    heading_deg: 147.826
  target:
    north_m: -1639.68
    east_m: 1031.53
    alt_m: 139.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1010.94
    east_m: 695.12
    alt_m: 129.35
    airspeed_mps: 27.074
    heading_deg: 327.194
  target:
    north_m: 1459.51
    east_m: -897.35
    alt_m: 129.35
  sensors:
  - radar
  - adsb
