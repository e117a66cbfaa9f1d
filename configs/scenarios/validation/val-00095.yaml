format: fisra-scenario/1
name: val-00095
description: 'generated: crossing, cooperative, conflict'
duration_s: 89.5
aircraft:
- id: uav1
  start:
    north_m: 266.48
    east_m: -735.35
    alt_m: 174.46
    airspeed_mps: 18.64
    heading_deg: 109.92
  target:
    north_m: -397.1
    east_m: 1095.77
    alt_m: 174.46
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -630.53
    east_m: -589.24
    alt_m: 181.32
    airspeed_mps: 22.182
    heading_deg: 43.165
  target:
    north_m: 885.17
    east_m: 832.36
    alt_m: 181.32
  sensors:
  - radar
  - adsb
