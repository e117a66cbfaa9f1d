format: fisra-scenario/1
name: mix-ap-00003
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 109.9
aircraft:
- id: uav1
  start:
    north_m: 407.02
    east_m: 1343.76
    alt_m: 263.5
    airspeed_mps: 26.058
    heading_deg: 253.149
  target:
    north_m: -559.32
    east_m: -1846.58
    alt_m: 263.5
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -1127.57
    east_m: -29.78
    alt_m: 205.73
    airspeed_mps: 19.819
    heading_deg: 2.228
  target:
    north_m: 993.52
    east_m: 52.76
    alt_m: 307.79
  climb_max_mps: 1.107
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
