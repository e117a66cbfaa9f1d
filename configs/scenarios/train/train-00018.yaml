format: fisra-scenario/1
name: train-00018
description: 'generated: vertical, radar vs adsb-out, symmetric conflict'
duration_s: 101.0
aircraft:
- id: uav1
  start:
    north_m: -388.48
    east_m: 1200.35
    alt_m: 181.44
    airspeed_mps: 27.767
    heading_deg: 287.934
  target:
    north_m: 451.62
    east_m: -1395.43
    alt_m: 181.44
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1131.13
    east_m: 558.84
    alt_m: 60.0
    airspeed_mps: 27.767
    heading_deg: 206.292
  target:
    north_m: -1314.96
    east_m: -649.66
    alt_m: 261.09
  climb_max_mps: 1.991
  sensors:
  - radar
  - adsb
  avoidance: false
