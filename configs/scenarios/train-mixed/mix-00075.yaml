format: fisra-scenario/1
name: mix-00075
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 106.7
aircraft:
- id: uav1
  start:
    north_m: 1061.44
    east_m: -579.38
    alt_m: 174.95
    airspeed_mps: 23.483
    heading_deg: 151.372
  target:
    north_m: -1388.1
    east_m: 757.68
    alt_m: 174.95
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1042.97
    east_m: 770.21
    alt_m: 184.44
    airspeed_mps: 25.436
    heading_deg: 328.349
  target:
    north_m: 1445.76
    east_m: -763.92
    alt_m: 184.44
  sensors:
  - radar
  avoidance: false
  adsb_out: false
