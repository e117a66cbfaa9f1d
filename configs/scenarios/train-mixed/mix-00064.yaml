format: fisra-scenario/1
name: mix-00064
description: 'generated: converging, radar vs avoids+adsb-out, conflict'
duration_s: 90.1
aircraft:
- id: uav1
  start:
    north_m: 117.71
    east_m: 791.04
    alt_m: 236.24
    airspeed_mps: 19.438
    heading_deg: 263.147
  target:
    north_m: -105.08
    east_m: -1062.86
    alt_m: 236.24
  sensors:
  - radar
- id: uav2
  start:
    north_m: -927.44
    east_m: -26.85
    alt_m: 233.7
    airspeed_mps: 22.576
    heading_deg: 1.449
  target:
    north_m: 1997.38
    east_m: 47.13
    alt_m: 233.7
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 640.73
    east_m: -589.01
    alt_m: 230.98
    airspeed_mps: 22.938
    heading_deg: 137.971
  target:
    north_m: -864.01
    east_m: 767.24
    alt_m: 230.98
  sensors:
  - radar
  - adsb
