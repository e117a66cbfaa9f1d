format: fisra-scenario/1
name: val-00011
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 86.5
aircraft:
- id: uav1
  start:
    north_m: -61.91
    east_m: -830.36
    alt_m: 166.28
    airspeed_mps: 21.606
    heading_deg: 85.736
  target:
    north_m: 130.53
    east_m: 1750.73
    alt_m: 166.28
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 173.38
    east_m: 723.45
    alt_m: 150.35
    airspeed_mps: 18.678
    heading_deg: 259.507
  target:
    north_m: -209.91
    east_m: -1346.04
    alt_m: 150.35
  sensors:
  - radar
  - adsb
  avoidance: false
