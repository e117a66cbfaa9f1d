format: fisra-scenario/1
name: val-00049
description: 'generated: head-on, cooperative, conflict'
duration_s: 94.6
aircraft:
- id: uav1
  start:
    north_m: -697.85
    east_m: -614.34
    alt_m: 249.73
    airspeed_mps: 21.341
    heading_deg: 41.358
  target:
    north_m: 977.23
    east_m: 860.28
    alt_m: 249.73
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 802.9
    east_m: 496.99
    alt_m: 258.04
    airspeed_mps: 22.241
    heading_deg: 213.772
  target:
    north_m: -886.62
    east_m: -632.84
    alt_m: 258.04
  sensors:
  - radar
  - adsb
