format: fisra-scenario/1
name: val-00028
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: 862.92
    east_m: 314.5
    alt_m: 207.55
    airspeed_mps: 20.226
    heading_deg: 200.025
  target:
    north_m: -1601.17
    east_m: -583.56
    alt_m: 207.55
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -710.3
    east_m: -613.62
    alt_m: 193.37
    airspeed_mps: 20.903
    heading_deg: 45.322
  target:
    north_m: 1355.52
    east_m: 1475.58
    alt_m: 193.37
  sensors:
  - radar
  avoidance: false
