format: fisra-scenario/1
name: val-00091
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 98.5
aircraft:
- id: uav1
  start:
    north_m: 600.53
    east_m: -801.62
    alt_m: 207.32
    airspeed_mps: 21.483
    heading_deg: 126.839
  target:
    north_m: -853.09
    east_m: 1138.75
    alt_m: 207.32
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -167.71
    east_m: 1177.16
    alt_m: 231.35
    airspeed_mps: 28.669
    heading_deg: 279.808
  target:
    north_m: 205.42
    east_m: -981.3
    alt_m: 231.35
  sensors:
  - radar
  - adsb
