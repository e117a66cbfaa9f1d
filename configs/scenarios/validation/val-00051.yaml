format: fisra-scenario/1
name: val-00051
description: 'generated: crossing, cooperative, conflict'
duration_s: 98.0
aircraft:
- id: uav1
  start:
    north_m: -802.7
    east_m: 468.03
    alt_m: 183.1
    airspeed_mps: 19.46
    heading_deg: 329.755
  target:
    north_m: 978.78
    east_m: -570.69
    alt_m: 183.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 207.55
    east_m: -1028.31
    alt_m: 165.69
    airspeed_mps: 23.449
    heading_deg: 102.347
  target:
    north_m: -283.27
    east_m: 1213.94
    alt_m: 165.69
  sensors:
  - radar
  - adsb
