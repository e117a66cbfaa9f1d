format: fisra-scenario/1
name: val-00048
description: 'generated: overtaking, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 104.0
aircraft:
- id: uav1
  start:
    north_m: -1040.95
    east_m: 161.65
    alt_m: 149.32
    airspeed_mps: 19.701
    heading_deg: 351.173
  target:
    north_m: 1941.63
    east_m: -301.52
    alt_m: 149.32
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1616.13
    east_m: 101.87
    alt_m: 160.72
    airspeed_mps: 34.0
    heading_deg: 358.454
  target:
    north_m: 1340.84
    east_m: 22.04
    alt_m: 160.72
  sensors:
  - radar
