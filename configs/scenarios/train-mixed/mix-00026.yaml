format: fisra-scenario/1
name: mix-00026
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 90.1
aircraft:
- id: uav1
  start:
    north_m: -607.5
    east_m: 805.53
    alt_m: 175.14
    airspeed_mps: 25.291
    heading_deg: 307.022
  target:
    north_m: 995.31
    east_m: -1319.74
    alt_m: 175.14
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 821.7
    east_m: 105.48
    alt_m: 169.71
    airspeed_mps: 20.048
    heading_deg: 188.919
  target:
    north_m: -1742.72
    east_m: -296.96
    alt_m: 169.71
  sensors:
  - radar
  - adsb
  avoidance: false
