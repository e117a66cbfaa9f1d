format: fisra-scenario/1
name: alone-gen-00006
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: 883.66
    east_m: 525.33
    alt_m: 120.86
    airspeed_mps: 25.776
    heading_deg: 210.731
  target:
    north_m: -1251.64
    east_m: -744.08
    alt_m: 120.86
  sensors:
  - radar
- id: uav2
  start:
    north_m: 825.02
    east_m: -238.49
    alt_m: 103.02
    airspeed_mps: 22.086
    heading_deg: 164.607
  target:
    north_m: -1049.26
    east_m: 277.51
    alt_m: 103.02
  sensors:
  - radar
  - adsb
  avoidance: false
