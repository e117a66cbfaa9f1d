format: fisra-scenario/1
name: val-00075
description: 'generated: crossing, adsb-only, conflict'
duration_s: 95.4
aircraft:
- id: uav1
  start:
    north_m: -900.61
    east_m: -785.15
    alt_m: 272.98
    airspeed_mps: 28.866
    heading_deg: 41.082
  target:
    north_m: 1057.15
    east_m: 921.62
    alt_m: 272.98
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 528.74
    east_m: 1001.3
    alt_m: 274.44
    airspeed_mps: 29.479
    heading_deg: 246.727
  target:
    north_m: -323.74
    east_m: -980.71
    alt_m: 274.44
  sensors:
  - adsb
