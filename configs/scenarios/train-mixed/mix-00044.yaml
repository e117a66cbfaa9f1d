format: fisra-scenario/1
name: mix-00044
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 90.4
aircraft:
- id: uav1
  start:
    north_m: 505.74
    east_m: -744.07
    alt_m: 142.39
    airspeed_mps: 22.182
    heading_deg: 125.782
  target:
    north_m: -875.58
    east_m: 1172.43
    alt_m: 142.39
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 199.0
    east_m: 1115.86
    alt_m: 119.73
    airspeed_mps: 27.384
    heading_deg: 260.906
  target:
    north_m: -277.71
    east_m: -1862.19
    alt_m: 119.73
  sensors:
  - adsb
- id: uav3
  start:
    north_m: -959.44
    east_m: -139.79
    alt_m: 125.33
    airspeed_mps: 24.11
    heading_deg: 9.358
  target:
    north_m: 1964.34
    east_m: 342.06
    alt_m: 125.33
  sensors:
  - radar
  - adsb
  avoidance: false
