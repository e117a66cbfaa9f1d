format: fisra-scenario/1
name: val-00046
description: 'generated: head-on, noncooperative, conflict'
duration_s: 89.1
aircraft:
- id: uav1
  start:
    north_m: 355.81
    east_m: -885.22
    alt_m: 151.19
    airspeed_mps: 25.994
    heading_deg: 111.897
  target:
    north_m: -414.18
    east_m: 1030.44
    alt_m: 151.19
  sensors:
  - radar
- id: uav2
  start:
    north_m: -216.2
    east_m: 936.38
    alt_m: 145.49
    airspeed_mps: 25.379
    heading_deg: 287.557
  target:
    north_m: 457.55
    east_m: -1193.1
    alt_m: 145.49
  sensors:
  - radar
  avoidance: false
  adsb_out: false
