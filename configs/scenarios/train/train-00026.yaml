format: fisra-scenario/1
name: train-00026
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 97.1
aircraft:
- id: uav1
  start:
    north_m: -879.25
    east_m: 956.75
    alt_m: 245.98
    airspeed_mps: 28.978
    heading_deg: 312.583
  target:
    north_m: 1340.47
    east_m: -1458.62
    alt_m: 245.98
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 1111.17
    east_m: -210.45
    alt_m: 248.1
    airspeed_mps: 25.582
    heading_deg: 171.322
  target:
    north_m: -1733.37
    east_m: 223.71
    alt_m: 248.1
  sensors:
  - radar
  - adsb
  avoidance: false
